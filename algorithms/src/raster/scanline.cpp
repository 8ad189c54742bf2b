// The teaching path: an object's vertex normals, its vertices lit and projected, its
// triangles split at the middle vertex and scanned line by line, and each scanline's pixels
// interpolated (flat, Gouraud) or lit (Phong): docs/lecture.md §4.4, step by step. Every
// step hands its numbers to the sink (NoTrace: nothing) and takes its formulas from the step
// policy (the reference functions, or a table's).
//
// Index: [SECTION] lighting  [SECTION] pixels  [SECTION] scanlines  [SECTION] triangles
//        [SECTION] objects
#include <algorithm>
#include <functional>
#include <numeric>
#include <string>

#include <glm/geometric.hpp>

#include "internal.h"
#include "shadelab/error.h"

namespace shadelab::detail {

namespace {

// [SECTION] lighting -------------------------------------------------------------------------

// The local model at world point P with unit normal N (docs/lecture.md §4.3): the light and
// view vectors are taken at P, and each shadow-casting light's map is probed at P. Traced,
// it keeps every term (and, when `record`, writes them to the trace, naming the record in
// `lighting`); untraced, it computes L_p' and K_t by the same steps.
template <class Sink, class Steps>
[[gnu::flatten]] SurfaceLight light_point(Context& ctx, Sink& sink, const Material& material,
                                          glm::vec3 P, glm::vec3 N, bool record,
                                          std::uint32_t& lighting) {
    const Steps steps = steps_of<Steps>(ctx);
    const glm::vec3 V = sample_lights<Sink::enabled>(ctx, P, N);
    ++ctx.stats.lighting_evaluations;
    const std::span<const LightSample> lights{ctx.samples.data(), ctx.scene.lights.size()};
    if constexpr (!Sink::enabled) {
        return evaluate_surface_light_with(steps, material, N, V, lights);
    } else {
        LocalModel& m = ctx.model;
        evaluate_local_model_with(steps, material, N, V, lights, glm::vec3(0.0f), m);
        // Gouraud vertices, flat faces and per-pixel Phong pixels; a vertex's or a face's
        // lighting finds no room once the trace budget is spent (lighting stays kNone).
        if (LightingSlot slot = record ? sink.lighting() : LightingSlot{}) {
            lighting = slot.index;
            fill_record(m, P, *slot.at);
            for (std::size_t i = 0; i < lights.size(); ++i)
                fill_record(m.lights[i], ctx.probes[i].result, ctx.probes[i].depth,
                            ctx.probes[i].occluder, slot.terms[i]);
        }
        return {m.L_surface, m.K_t};
    }
}

// [SECTION] pixels ---------------------------------------------------------------------------

// Where a scanline crosses one edge, with everything interpolated there: x and z, and I
// (Gouraud: the intensity; flat: the face's; Phong: the normal N), P and K_t.
struct Crossing {
    float x = 0.0f, z = 0.0f;
    glm::vec3 I{0.0f}, P{0.0f};
    float K_t = 0.0f;
};

// One span of an opaque Phong triangle: the depth test and N_p (and P_p) per pixel as in
// draw_span below; the visible pixels join the batch (phong_lanes.cpp), which is lit whenever
// it is full and at the end of the object. Lanes are written back in the order they joined, so a
// nearer surface joining later still writes last: the image is as if lit one by one. Traced, every
// pixel of the span in the region gets its record now and its I_p when its batch is lit.
template <class Sink>
void phong_span(Context& ctx, Sink& sink, const Material& m, int y, PixelRange cols, float x_a,
                float x_b, float z_a, float z_b, glm::vec3 N_a, glm::vec3 N_b, glm::vec3 P_a,
                glm::vec3 P_b, glm::vec3 face_N, Slot<ScanlineRecord> scanline) {
    PhongBatch& b = ctx.phong;
    const std::size_t row = std::size_t(y) * std::size_t(ctx.frame.width);
    float* depth_row = ctx.image.depth.data() + row;
    const float inv_dx = span_inverse(x_a, x_b);
    for (int x = cols.first; x < cols.end; ++x) {
        const SpanWeights w = span_weights(x_a, x_b, inv_dx, float(x) + 0.5f);
        const float z_p = interpolate_span(z_a, z_b, w);
        const bool beyond_far = z_p > 1.0f;
        const bool pass = !beyond_far && z_p < depth_row[x];
        [[maybe_unused]] std::uint32_t record = kNone;
        if (Slot<PixelRecord> p = sink.pixel(scanline, x, y)) {
            // A lit pixel gets its L_p' when its batch is lit; a hidden one keeps I_p = 0.
            p->flags = pass ? PixelDepthPass | PixelLit : beyond_far ? PixelBeyondFar : 0u;
            p->z_p = z_p;
            record = p.index;
        }
        if (!pass) continue;
        depth_row[x] = z_p;
        const glm::vec3 N_p = phong_normal(N_a, N_b, w, face_N);
        const int k = b.count++;
        b.pixel[k] = row + std::size_t(x);
        if constexpr (Sink::enabled) {
            b.record[k] = record;
            if (record != kNone) ++b.recorded, sink.expect_lightings(1);
        }
        b.Nx[k] = N_p.x, b.Ny[k] = N_p.y, b.Nz[k] = N_p.z;
        // P_p only where the lighting reads it (untraced: else the lanes keep their zeros).
        if (Sink::enabled || ctx.needs_surface_point) {
            const glm::vec3 P_p = interpolate_span(P_a, P_b, w);
            b.Px[k] = P_p.x, b.Py[k] = P_p.y, b.Pz[k] = P_p.z;
        }
        if (b.count == kLanes) light_phong_batch(ctx, sink, m);
    }
}

// One scanline's pixels from x_a to x_b: the depth test, then
//   I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)     (Gouraud; flat: the face's)
//   N_p the same with N, normalised, and the local model at the pixel  (Phong)
// and, for glass, L_t = K_t L_b + (1 − K_t) I_p over what is already drawn.
template <ShadingMode Mode, bool Transparent, class Sink, class Steps>
void draw_span(Context& ctx, Sink& sink, const ObjectContext& oc, int y, PixelRange cols,
               const Crossing& a, const Crossing& b, glm::vec3 face_N,
               Slot<ScanlineRecord> scanline) {
    if constexpr (Mode == ShadingMode::Phong && !Transparent && !Steps::kTable) {
        // Opaque Phong pixels are lit in lanes, with the same steps (phong_span above).
        phong_span(ctx, sink, *oc.material, y, cols, a.x, b.x, a.z, b.z, a.I, b.I, a.P, b.P, face_N,
                   scanline);
        return;
    }
    const Steps steps = steps_of<Steps>(ctx);
    const std::size_t row = std::size_t(y) * std::size_t(ctx.frame.width);
    glm::vec3* color_row = ctx.image.color.data() + row;
    float* depth_row = ctx.image.depth.data() + row;
    const float inv_dx = span_inverse(a.x, b.x);
    if constexpr (!Sink::enabled && !Transparent && !Steps::kTable) {
        // Untraced opaque flat and Gouraud pixels: the same steps, without a record's flags
        // and with stores the compiler may make unconditional (a hidden pixel's colour and
        // depth are stored back as they were): 9 % fewer instructions for the head.
        std::uint64_t written = 0;
        for (int x = cols.first; x < cols.end; ++x) {
            const SpanWeights w = span_weights(a.x, b.x, inv_dx, float(x) + 0.5f);
            const float z_p = interpolate_span(a.z, b.z, w);
            const bool pass = !(z_p > 1.0f) & (z_p < depth_row[x]);
            glm::vec3 I_p = a.I;
            if constexpr (Mode == ShadingMode::Gouraud) I_p = interpolate_span(a.I, b.I, w);
            const glm::vec3 old = color_row[x];
            color_row[x] = {pass ? I_p.x : old.x, pass ? I_p.y : old.y, pass ? I_p.z : old.z};
            depth_row[x] = pass ? z_p : depth_row[x];
            written += pass;
        }
        ctx.stats.pixels_written += written;
        return;
    }
    for (int x = cols.first; x < cols.end; ++x) {
        const Slot<PixelRecord> record = sink.pixel(scanline, x, y);
        const float x_p = float(x) + 0.5f;
        const SpanWeights w = steps.span_weights(a.x, b.x, inv_dx, x_p);
        const float z_p = interpolate_span(a.z, b.z, w);
        std::uint32_t flags = 0;
        const bool beyond_far = z_p > 1.0f;
        const bool pass = !beyond_far && z_p < depth_row[x];
        glm::vec3 I_p = a.I;
        if (pass) {
            float K_t = 0.0f;
            if constexpr (Mode == ShadingMode::Phong) {
                // N_p interpolated like I_p, renormalised, and lit at the pixel.
                const glm::vec3 N_p = steps.phong_normal(a.I, b.I, w, face_N);
                glm::vec3 P_p{0.0f};
                if (Sink::enabled || ctx.needs_surface_point) P_p = interpolate_span(a.P, b.P, w);
                std::uint32_t lighting = kNone;
                const SurfaceLight m = light_point<Sink, Steps>(ctx, sink, *oc.material, P_p, N_p,
                                                                bool(record), lighting);
                I_p = m.L_surface;
                K_t = m.K_t;
                if (lighting != kNone) flags |= PixelLit;
            } else if constexpr (Mode == ShadingMode::Gouraud) {
                I_p = steps.span_I(a.I, b.I, w);
            }
            if constexpr (Transparent) {
                if constexpr (Mode == ShadingMode::Gouraud) K_t = interpolate_span(a.K_t, b.K_t, w);
                if constexpr (Mode == ShadingMode::Flat) K_t = a.K_t;  // the face's
                // L_t = K_t · L_b + (1 − K_t) · L_p': over what is already drawn.
                const glm::vec3 L_b = color_row[x];
                color_row[x] = steps.composite(K_t, L_b, I_p);
                flags |= PixelTransparent;
                if (record) sink.composite(record.index, L_b, K_t, color_row[x]);
            } else {
                color_row[x] = I_p;
                depth_row[x] = z_p;
            }
            flags |= PixelDepthPass;
            ++ctx.stats.pixels_written;
        } else {
            if (beyond_far) flags |= PixelBeyondFar;
            // A hidden pixel's record holds what the lecture's formula gives there (Gouraud:
            // I_p interpolated; flat: the face's I), or 0 where nothing was computed (Phong
            // lights only visible pixels): never a number left over from another step.
            if constexpr (Sink::enabled && Mode == ShadingMode::Gouraud)
                I_p = steps.span_I(a.I, b.I, w);
            if constexpr (Mode == ShadingMode::Phong) I_p = glm::vec3(0.0f);
        }
        if (record) {
            record->flags = flags;
            record->z_p = z_p;
            record->I_p = I_p;
        }
    }
}

// [SECTION] scanlines ------------------------------------------------------------------------

// The scanline y_p crosses edge 1–2 at a (weights w = edge_weights(y_1, y_2, y_p)):
//   x_a = x_1 w_1 + x_2 w_2,  I_a = I_1 w_1 + I_2 w_2  (and z_a; N_a, P_a in Phong).
template <ShadingMode Mode, bool Transparent, class Sink, class Steps>
[[gnu::always_inline]] inline Crossing cross_edge(const Context& ctx, const Steps& steps,
                                                  const WorkVertex& v_1, const WorkVertex& v_2,
                                                  EdgeWeights w, const FlatFace& flat) {
    Crossing c;
    c.x = steps.edge_x(v_1.x, v_2.x, w);
    c.z = interpolate_edge(v_1.z, v_2.z, w);
    c.I = flat.I;
    c.K_t = flat.K_t;  // flat: the face's, as its I
    if constexpr (Mode == ShadingMode::Gouraud) c.I = steps.edge_I(v_1.I, v_2.I, w);
    if constexpr (Mode == ShadingMode::Phong) {
        c.I = steps.edge_I(v_1.N, v_2.N, w);
        if (Sink::enabled || ctx.needs_surface_point) c.P = interpolate_edge(v_1.P, v_2.P, w);
    }
    if constexpr (Transparent && Mode == ShadingMode::Gouraud)
        c.K_t = interpolate_edge(v_1.K_t, v_2.K_t, w);
    return c;
}

// Scans one triangle whose vertices have screen positions (docs/lecture.md §4.4.2 step 3).
// Split at the middle vertex: above it the crossed edges share the top vertex, below it the
// bottom one; that shared vertex is vertex 1, edge a is 1–2 and edge b is 1–3.
template <ShadingMode Mode, bool Transparent, class Sink, class Steps>
void scan_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, const WorkVertex* wv[3],
                   glm::vec3 face_N, const FlatFace& flat, Slot<TriangleRecord> triangle) {
    const Steps steps = steps_of<Steps>(ctx);
    // Sort by screen y (ties by x, so the order is deterministic): top, middle, bottom.
    std::array<const WorkVertex*, 3> s = {wv[0], wv[1], wv[2]};
    std::sort(s.begin(), s.end(), [](const WorkVertex* p, const WorkVertex* q) {
        return p->y < q->y || (p->y == q->y && p->x < q->x);
    });
    const WorkVertex &T = *s[0], &M = *s[1], &B = *s[2];
    if (triangle) triangle->top = T.record, triangle->mid = M.record, triangle->bottom = B.record;

    for (int half = 0; half < 2; ++half) {
        const WorkVertex& v_1 = half == 0 ? T : B;
        const WorkVertex& v_2 = M;
        const WorkVertex& v_3 = half == 0 ? B : T;
        const PixelRange rows = half == 0 ? pixel_centres_in(T.y, M.y, ctx.frame.height)
                                          : pixel_centres_in(M.y, B.y, ctx.frame.height);
        // The window's rows only (internal.h, RowWindow): other bands draw the rest.
        const int end = std::min(rows.end, ctx.rows.end);
        for (int y = std::max(rows.first, ctx.rows.first); y < end; ++y) {
            const float y_p = float(y) + 0.5f;
            // The scanline crosses edge 1–2 at a and edge 1–3 at b.
            const EdgeWeights w_a = steps.edge_weights(v_1.y, v_2.y, y_p);
            const EdgeWeights w_b = steps.edge_weights(v_1.y, v_3.y, y_p);
            const Crossing a = cross_edge<Mode, Transparent, Sink>(ctx, steps, v_1, v_2, w_a, flat);
            const Crossing b = cross_edge<Mode, Transparent, Sink>(ctx, steps, v_1, v_3, w_b, flat);
            // Its pixels: the centres from x_a to x_b (either may be the left one).
            const PixelRange cols =
                pixel_centres_in(std::min(a.x, b.x), std::max(a.x, b.x), ctx.frame.width);
            ++ctx.stats.scanlines;
            ctx.stats.pixels_tested += std::uint64_t(cols.end - cols.first);
            clear_row(ctx, y);
            const Slot<ScanlineRecord> scanline = sink.scanline(triangle, y);
            if (scanline) {
                ScanlineRecord& r = *scanline.at;
                r.half = std::uint16_t(half);
                r.w_a1 = w_a.w_1, r.w_a2 = w_a.w_2, r.w_b1 = w_b.w_1, r.w_b3 = w_b.w_2;
                r.x_a = a.x, r.x_b = b.x, r.z_a = a.z, r.z_b = b.z;
                r.I_a = a.I, r.I_b = b.I, r.K_t_a = a.K_t, r.K_t_b = b.K_t;
                r.first_x = std::uint16_t(std::max(cols.first, 0));
                if constexpr (Mode == ShadingMode::Phong)  // after the pending lanes'
                    r.first_lighting = sink.lighting_count() + std::uint32_t(ctx.phong.recorded);
            }
            draw_span<Mode, Transparent, Sink, Steps>(ctx, sink, oc, y, cols, a, b, face_N,
                                                      scanline);
        }
    }
}

// [SECTION] triangles ------------------------------------------------------------------------

// Twice the signed screen area; zero means every pixel centre misses the triangle.
inline float twice_area(const WorkVertex* const wv[3]) {
    return (wv[1]->x - wv[0]->x) * (wv[2]->y - wv[0]->y) -
           (wv[2]->x - wv[0]->x) * (wv[1]->y - wv[0]->y);
}

// Counts a screen triangle as drawn or, with no area (every pixel centre misses it), as
// skipped; true when drawn.
inline bool count_screen_triangle(Context& ctx, float area2) {
    ++(area2 == 0.0f ? ctx.stats.triangles_skipped : ctx.stats.triangles_drawn);
    return area2 != 0.0f;
}

// scan_triangle in the object's mode, opaque or transparent.
template <class Sink, class Steps>
void scan_in_mode(Context& ctx, Sink& sink, const ObjectContext& oc, const WorkVertex* wv[3],
                  glm::vec3 face_N, const FlatFace& flat, Slot<TriangleRecord> r) {
    constexpr auto Flat = ShadingMode::Flat, Gouraud = ShadingMode::Gouraud,
                   Phong = ShadingMode::Phong;
    auto scan = [&]<ShadingMode Mode>() {
        oc.transparent
            ? scan_triangle<Mode, true, Sink, Steps>(ctx, sink, oc, wv, face_N, flat, r)
            : scan_triangle<Mode, false, Sink, Steps>(ctx, sink, oc, wv, face_N, flat, r);
    };
    switch (oc.mode) {
        case Flat:
            scan.template operator()<Flat>();
            break;
        case Gouraud:
            scan.template operator()<Gouraud>();
            break;
        case Phong:
            scan.template operator()<Phong>();
            break;
    }
}

// One screen triangle: recorded, skipped when it has no area, else scanned in its mode.
template <class Sink, class Steps>
void draw_screen_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, std::uint32_t tri,
                          std::uint32_t clip_part, const WorkVertex* wv[3], glm::vec3 face_N,
                          const FlatFace& flat) {
    const float area2 = twice_area(wv);
    Slot<TriangleRecord> r;
    if constexpr (Sink::enabled) {
        r = sink.triangle(oc.object, tri, std::min({wv[0]->x, wv[1]->x, wv[2]->x}),
                          std::min({wv[0]->y, wv[1]->y, wv[2]->y}),
                          std::max({wv[0]->x, wv[1]->x, wv[2]->x}),
                          std::max({wv[0]->y, wv[1]->y, wv[2]->y}));
    }
    if (r) {
        r->clip_part = clip_part;
        r->shading = std::uint32_t(oc.mode);
        r->outcome =
            std::uint32_t(area2 == 0.0f ? TriangleOutcome::ZeroArea : TriangleOutcome::Drawn);
        for (int k = 0; k < 3; ++k) r->v[k] = wv[k]->record;
        r->lighting = flat.lighting;
        r->I_flat = flat.I;
        r->transparent = oc.transparent;
    }
    if (count_screen_triangle(ctx, area2))
        scan_in_mode<Sink, Steps>(ctx, sink, oc, wv, face_N, flat, r);
}

// A triangle that never reaches the screen, recorded with the reason.
template <class Sink>
void skip_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, std::uint32_t tri,
                   const std::vector<WorkVertex>& work, const Triangle& t, TriangleOutcome why) {
    ++ctx.stats.triangles_skipped;
    if (Slot<TriangleRecord> r = sink.triangle(oc.object, tri)) {
        r->outcome = std::uint32_t(why);
        r->shading = std::uint32_t(oc.mode);
        for (int k = 0; k < 3; ++k) r->v[k] = work[t[k]].record;
    }
}

// Puts a vertex on the screen: pixels, y down, and its depth (NDC z). `index` names it in
// the error: a mesh vertex, or (clip) the triangle it cuts.
template <class Sink>
void project_to_screen(const Context& ctx, Sink& sink, const Object& object,
                       std::uint32_t object_index, WorkVertex& v, std::uint32_t index, bool clip) {
    const glm::vec3 ndc = glm::vec3(v.clip) / v.clip.w;
    v.x = (ndc.x + 1.0f) * 0.5f * float(ctx.frame.width);
    v.y = (1.0f - ndc.y) * 0.5f * float(ctx.frame.height);
    v.z = ndc.z;
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
        throw InputError(ErrorCode::BadGeometry,
                         "objects/" + std::to_string(object_index) + " (" + object.name + ")",
                         (clip ? "a near-clipped vertex of triangle " : "vertex ") +
                             std::to_string(index) + " projects to (" + std::to_string(v.x) + ", " +
                             std::to_string(v.y) +
                             "), which is not a finite point; scale the scene down");
    if (v.record != kNone) {
        if (VertexRecord* r = sink.vertex_at(v.record)) r->x = v.x, r->y = v.y, r->z = v.z;
    }
}

// One mesh triangle: its face normal, (flat) its one lighting at the centroid, then the
// screen triangle, or the polygon left by clipping as a fan, each handed to
// emit(wv, clip part, face_N, flat): drawn (draw_object) or kept for the bands (prepare_scene).
template <class Sink, class Steps, class Emit>
void draw_triangle(Context& ctx, Sink& sink, const ObjectContext& oc, const Object& object,
                   std::vector<WorkVertex>& work, std::uint32_t t, Emit&& emit) {
    const Steps steps = steps_of<Steps>(ctx);
    const Mesh& mesh = object.mesh;
    const Triangle& tri = mesh.triangles[t];
    const glm::vec3 p_1 = mesh.positions[tri[0]], p_2 = mesh.positions[tri[1]],
                    p_3 = mesh.positions[tri[2]];
    const FaceNormal face = steps.face_normal(p_1, p_2, p_3);
    const glm::vec3 face_N = face.unit ? *face.unit : glm::vec3(0.0f, 0.0f, 1.0f);
    // Flat: one lighting for the whole face, at its centroid, with its unit normal.
    FlatFace flat;
    if (oc.mode == ShadingMode::Flat) {
        const SurfaceLight m = light_point<Sink, Steps>(
            ctx, sink, *oc.material, (p_1 + p_2 + p_3) / 3.0f, face_N, oc.traced, flat.lighting);
        flat.I = m.L_surface;
        flat.K_t = m.K_t;
    }
    const WorkVertex &a = work[tri[0]], &b = work[tri[1]], &c = work[tri[2]];
    const float W = float(ctx.frame.width), H = float(ctx.frame.height);
    if (in_front(a) && in_front(b) && in_front(c) && in_guard_band(a, W, H) &&
        in_guard_band(b, W, H) && in_guard_band(c, W, H)) {
        const WorkVertex* wv[3] = {&a, &b, &c};
        emit(wv, 0u, face_N, flat);
        return;
    }
    if (!in_front(a) && !in_front(b) && !in_front(c)) {
        skip_triangle(ctx, sink, oc, t, work, tri, TriangleOutcome::BehindCamera);
        return;
    }
    // Clipped: the new vertices are recorded as they are made, naming the edge they cut.
    auto project = [&](WorkVertex& v) {
        project_to_screen(ctx, sink, object, oc.object, v, t, true);
    };
    auto made = [&](WorkVertex& v, const ClipOrigin& o) {
        if (Slot<VertexRecord> r = sink.vertex(oc.object)) {
            r->P = v.P, r->N = v.N, r->I = v.I, r->K_t = v.K_t;
            r->x = v.x, r->y = v.y, r->z = v.z;
            r->clip_from = o.from, r->clip_to = o.to, r->clip_t = o.t;
            v.record = r.index;
        }
    };
    const ClipPolygon poly = clip_triangle(a, b, c, W, H, project, made);
    if (poly.count < 3) {
        skip_triangle(ctx, sink, oc, t, work, tri, TriangleOutcome::OffScreen);
        return;
    }
    ++ctx.stats.clipped;
    // The polygon as a fan from its first vertex: parts 0, 1, … of the triangle.
    for (int k = 1; k + 1 < poly.count; ++k) {
        const WorkVertex* part[3] = {&poly.v[0], &poly.v[std::size_t(k)],
                                     &poly.v[std::size_t(k + 1)]};
        emit(part, std::uint32_t(k - 1), face_N, flat);
    }
}

// [SECTION] objects --------------------------------------------------------------------------

// Every vertex to clip space, lit there in Gouraud shading (I_1, I_2, I_3 of the lecture),
// then those in front of the near plane to the screen.
template <class Sink, class Steps>
std::vector<WorkVertex> prepare_vertices(Context& ctx, Sink& sink, const ObjectContext& oc,
                                         const Object& object, const NormalAveraging& normals) {
    const Mesh& mesh = object.mesh;
    std::vector<WorkVertex> work(mesh.positions.size());
    for (std::uint32_t i = 0; i < work.size(); ++i) {
        WorkVertex& v = work[i];
        v.P = mesh.positions[i];
        v.N = oc.mode != ShadingMode::Flat ? normals.vertices[i].unit : glm::vec3(0.0f);
        v.clip = ctx.frame.view_proj * glm::vec4(v.P, 1.0f);
        v.key = i;
        std::uint32_t lighting = kNone;
        if (oc.mode == ShadingMode::Gouraud) {
            const SurfaceLight m =
                light_point<Sink, Steps>(ctx, sink, *oc.material, v.P, v.N, oc.traced, lighting);
            v.I = m.L_surface;
            v.K_t = m.K_t;
        }
        if (Slot<VertexRecord> r = sink.vertex(oc.object)) {
            r->vertex = i;
            r->P = v.P, r->N = v.N, r->I = v.I, r->K_t = v.K_t;
            r->lighting = lighting;
            v.record = r.index;
        }
    }
    for (std::uint32_t i = 0; i < work.size(); ++i) {
        if (in_front(work[i])) project_to_screen(ctx, sink, object, oc.object, work[i], i, false);
    }
    return work;
}

// The order the triangles are drawn in: the mesh's, or for glass back to front, so each
// composites over what lies behind it.
std::vector<std::uint32_t> drawing_order(const Mesh& mesh, const std::vector<WorkVertex>& work,
                                         bool transparent) {
    std::vector<std::uint32_t> order(mesh.triangles.size());
    std::iota(order.begin(), order.end(), 0u);
    if (!transparent) return order;
    std::vector<float> depth(mesh.triangles.size());
    for (std::uint32_t t = 0; t < depth.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        depth[t] = work[tri[0]].clip.w + work[tri[1]].clip.w + work[tri[2]].clip.w;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return depth[a] > depth[b]; });
    return order;
}

ObjectContext object_context(const Context& ctx, std::uint32_t object_index) {
    const Object& object = ctx.scene.objects[object_index];
    ObjectContext oc;
    oc.object = object_index;
    oc.material = &ctx.scene.materials[object.material];
    oc.mode = ctx.options.shading ? *ctx.options.shading : shading_of(ctx.scene, object);
    oc.transparent = oc.material->transparent;
    return oc;
}

// Steps 1 and 2 of an object: N_v = Σ N_i / m (docs/lecture.md §4.4.2 step 1; flat shading
// has none), then the vertices lit (Gouraud) and projected.
template <class Sink, class Steps>
std::vector<WorkVertex> object_vertices(Context& ctx, Sink& sink, const ObjectContext& oc) {
    const Object& object = ctx.scene.objects[oc.object];
    NormalAveraging normals;
    if (oc.mode != ShadingMode::Flat) {
        if constexpr (Steps::kTable)
            normals = average_vertex_normals(object.mesh, ctx.scene.normal_weighting, *ctx.table.f);
        else
            normals = average_vertex_normals(object.mesh, ctx.scene.normal_weighting);
        sink.normals(oc.object, normals);
    }
    return prepare_vertices<Sink, Steps>(ctx, sink, oc, object, normals);
}

}  // namespace

template <class Sink, class Steps>
void draw_object(Context& ctx, Sink& sink, std::uint32_t object_index) {
    const Object& object = ctx.scene.objects[object_index];
    ObjectContext oc = object_context(ctx, object_index);
    oc.traced = sink.begin_object(object_index, oc.mode, object.material);
    // 1., 2. The vertex normals, the vertices lit and projected.
    std::vector<WorkVertex> work = object_vertices<Sink, Steps>(ctx, sink, oc);
    // 3. The triangles, scanline by scanline.
    ctx.stats.triangles_in += object.mesh.triangles.size();
    for (std::uint32_t t : drawing_order(object.mesh, work, oc.transparent)) {
        draw_triangle<Sink, Steps>(ctx, sink, oc, object, work, t,
                                   [&](const WorkVertex* wv[3], std::uint32_t part,
                                       glm::vec3 face_N, const FlatFace& flat) {
                                       draw_screen_triangle<Sink, Steps>(ctx, sink, oc, t, part, wv,
                                                                         face_N, flat);
                                   });
    }
    if (ctx.phong.count) light_phong_batch(ctx, sink, *oc.material);  // the object's last pixels
    sink.end_object();
}

void prepare_scene(Context& ctx, const std::vector<std::uint32_t>& order, int band_rows,
                   PreparedScene& out) {
    NoTrace none;
    out.objects.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        PreparedObject& po = out.objects[k];
        po.oc = object_context(ctx, order[k]);
        const Object& object = ctx.scene.objects[order[k]];
        po.vertices = object_vertices<NoTrace, ReferenceSteps>(ctx, none, po.oc);
        ctx.stats.triangles_in += object.mesh.triangles.size();
        // A clipped triangle's polygon vertices follow the mesh's.
        std::vector<WorkVertex> made;
        const auto mesh_vertices = std::uint32_t(po.vertices.size());
        for (std::uint32_t t : drawing_order(object.mesh, po.vertices, po.oc.transparent)) {
            draw_triangle<NoTrace, ReferenceSteps>(
                ctx, none, po.oc, object, po.vertices, t,
                [&](const WorkVertex* wv[3], std::uint32_t, glm::vec3 face_N,
                    const FlatFace& flat) {
                    if (!count_screen_triangle(ctx, twice_area(wv))) return;
                    PreparedTriangle& p = out.triangles.emplace_back();
                    p.object = std::uint32_t(k);
                    p.face_N = face_N;
                    p.flat = flat;
                    const WorkVertex* base = po.vertices.data();
                    const std::less<const WorkVertex*> before;  // any two pointers
                    for (int i = 0; i < 3; ++i) {
                        if (!before(wv[i], base) && before(wv[i], base + mesh_vertices)) {
                            p.v[i] = std::uint32_t(wv[i] - base);
                        } else {
                            p.v[i] = mesh_vertices + std::uint32_t(made.size());
                            made.push_back(*wv[i]);
                        }
                    }
                });
        }
        po.vertices.insert(po.vertices.end(), made.begin(), made.end());
    }
    // The bands each triangle's rows reach, then the triangles of each band in drawing order
    // (counted, then placed).
    const int height = ctx.frame.height;
    out.band_rows = band_rows;
    const int bands = (height + band_rows - 1) / band_rows;
    auto band_range = [&](const PreparedTriangle& p) {
        const std::vector<WorkVertex>& v = out.objects[p.object].vertices;
        const float lo = std::min({v[p.v[0]].y, v[p.v[1]].y, v[p.v[2]].y});
        const float hi = std::max({v[p.v[0]].y, v[p.v[1]].y, v[p.v[2]].y});
        const PixelRange rows = pixel_centres_in(lo, hi, height);
        if (rows.end == rows.first) return std::pair{0, 0};  // no row's centre
        return std::pair{rows.first / band_rows, (rows.end + band_rows - 1) / band_rows};
    };
    out.band_start.assign(std::size_t(bands) + 1, 0);
    for (const PreparedTriangle& p : out.triangles) {
        const auto [first, end] = band_range(p);
        for (int b = first; b < end; ++b) ++out.band_start[std::size_t(b) + 1];
    }
    for (int b = 0; b < bands; ++b)
        out.band_start[std::size_t(b) + 1] += out.band_start[std::size_t(b)];
    out.band_triangles.resize(out.band_start.back());
    std::vector<std::uint32_t> next(out.band_start.begin(), out.band_start.end() - 1);
    for (std::uint32_t i = 0; i < out.triangles.size(); ++i) {
        const auto [first, end] = band_range(out.triangles[i]);
        for (int b = first; b < end; ++b) out.band_triangles[next[std::size_t(b)]++] = i;
    }
}

void draw_band(Context& ctx, const PreparedScene& scene, int band) {
    NoTrace none;
    const int rows = scene.band_rows;
    ctx.rows = {band * rows, std::min((band + 1) * rows, ctx.frame.height)};
    const std::uint32_t* it = scene.band_triangles.data() + scene.band_start[std::size_t(band)];
    const std::uint32_t* end =
        scene.band_triangles.data() + scene.band_start[std::size_t(band) + 1];
    const PreparedObject* object = nullptr;
    for (; it != end; ++it) {
        const PreparedTriangle& p = scene.triangles[*it];
        const PreparedObject& po = scene.objects[p.object];
        if (object != &po) {  // lanes never mix materials
            if (object && ctx.phong.count) light_phong_batch(ctx, none, *object->oc.material);
            object = &po;
        }
        const WorkVertex* wv[3] = {&po.vertices[p.v[0]], &po.vertices[p.v[1]],
                                   &po.vertices[p.v[2]]};
        scan_in_mode<NoTrace, ReferenceSteps>(ctx, none, po.oc, wv, p.face_N, p.flat,
                                              Slot<TriangleRecord>{});
    }
    if (object && ctx.phong.count) light_phong_batch(ctx, none, *object->oc.material);
    finish_rows(ctx);
}

template void draw_object<NoTrace, ReferenceSteps>(Context&, NoTrace&, std::uint32_t);
template void draw_object<TraceRecorder, ReferenceSteps>(Context&, TraceRecorder&, std::uint32_t);
template void draw_object<NoTrace, TableSteps>(Context&, NoTrace&, std::uint32_t);
template void draw_object<TraceRecorder, TableSteps>(Context&, TraceRecorder&, std::uint32_t);

}  // namespace shadelab::detail
