// The JSON export of a trace: every record with the field names of trace.h.
#include <array>
#include <new>
#include <ostream>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/formats/trace_sections.h"

namespace shadelab {

using nlohmann::json;

static json vec(glm::vec3 v) {
    return json::array({v.x, v.y, v.z});
}
static json index(std::uint32_t i) {
    return i == kNone ? json(nullptr) : json(i);
}

static void to_json(json& j, const MaterialRecord& r) {
    j = {{"K_d", vec(r.K_d)},
         {"K_r", vec(r.K_r)},
         {"specular", to_string(SpecularModel(r.specular))},
         {"n", r.n},
         {"ambient", to_string(AmbientMode(r.ambient))},
         {"ambient_fraction", r.ambient_fraction},
         {"ambient_constant", vec(r.ambient_constant)},
         {"transparent", r.transparent != 0},
         {"K_0", r.K_0},
         {"K_1", r.K_1},
         {"p", r.p}};
}
static void to_json(json& j, const ObjectRecord& r) {
    j = {{"object", r.object},
         {"shading", to_string(ShadingMode(r.shading))},
         {"material", r.material},
         {"first_normal", r.first_normal},
         {"normal_count", r.normal_count},
         {"first_vertex", r.first_vertex},
         {"vertex_count", r.vertex_count},
         {"first_triangle", r.first_triangle},
         {"triangle_count", r.triangle_count}};
}
static void to_json(json& j, const NormalRecord& r) {
    j = {{"object", r.object},
         {"vertex", r.vertex},
         {"first_contribution", r.first_contribution},
         {"m", r.m},
         {"sum", vec(r.sum)},
         {"weight_sum", r.weight_sum},
         {"N_v", vec(r.N_v)},
         {"unit", vec(r.unit)},
         {"outcome", to_string(NormalOutcome(r.outcome))}};
}
static void to_json(json& j, const NormalContribution& r) {
    j = {{"face", r.face}, {"N_i", vec(r.N_i)}, {"weight", r.weight}};
}
static void to_json(json& j, const VertexRecord& r) {
    j = {{"object", r.object},
         {"vertex", index(r.vertex)},
         {"P", vec(r.P)},
         {"N", vec(r.N)},
         {"x", r.x},
         {"y", r.y},
         {"z", r.z},
         {"I", vec(r.I)},
         {"K_t", r.K_t},
         {"lighting", index(r.lighting)},
         {"clip_from", index(r.clip_from)},
         {"clip_to", index(r.clip_to)},
         {"clip_t", r.clip_t}};
}
static void to_json(json& j, const LightingRecord& r) {
    j = {{"P", vec(r.P)},
         {"N", vec(r.N)},
         {"V", vec(r.V)},
         {"L_d", vec(r.L_d)},
         {"L_r", vec(r.L_r)},
         {"L_c", vec(r.L_c)},
         {"L_surface", vec(r.L_surface)},
         {"cos_beta", r.cos_beta},
         {"K_t", r.K_t}};
}
static const char* shadow_name(std::uint32_t s) {
    switch (ShadowResult(s)) {
        case ShadowResult::NotTested:
            return "not-tested";
        case ShadowResult::Lit:
            return "lit";
        case ShadowResult::Blocked:
            return "blocked";
        case ShadowResult::OutsideMap:
            return "outside-map";
    }
    return "?";
}
static void to_json(json& j, const LightTermRecord& r) {
    j = {{"L", vec(r.L)},
         {"R", vec(r.R)},
         {"cos_theta", r.cos_theta},
         {"cos_alpha", r.cos_alpha},
         {"cos_n_alpha", r.cos_n_alpha},
         {"K_r", vec(r.K_r)},
         {"L_d", vec(r.L_d)},
         {"L_r", vec(r.L_r)},
         {"shadow", shadow_name(r.shadow)},
         {"shadow_depth", r.shadow_depth},
         {"occluder_depth", r.occluder_depth}};
}
static const char* outcome_name(std::uint32_t o) {
    switch (TriangleOutcome(o)) {
        case TriangleOutcome::Drawn:
            return "drawn";
        case TriangleOutcome::ZeroArea:
            return "zero-area";
        case TriangleOutcome::BehindCamera:
            return "behind-camera";
        case TriangleOutcome::OffScreen:
            return "off-screen";
    }
    return "?";
}
static void to_json(json& j, const TriangleRecord& r) {
    j = {{"object", r.object},
         {"triangle", r.triangle},
         {"clip_part", r.clip_part},
         {"outcome", outcome_name(r.outcome)},
         {"shading", to_string(ShadingMode(r.shading))},
         {"v", {index(r.v[0]), index(r.v[1]), index(r.v[2])}},
         {"top", index(r.top)},
         {"mid", index(r.mid)},
         {"bottom", index(r.bottom)},
         {"lighting", index(r.lighting)},
         {"I_flat", vec(r.I_flat)},
         {"first_scanline", r.first_scanline},
         {"scanline_count", r.scanline_count},
         {"first_y", r.first_y},
         {"transparent", r.transparent != 0}};
}
static void to_json(json& j, const LightRecord& r) {
    j = {{"type", LightType(r.type) == LightType::Directional ? "directional" : "point"},
         {"position", vec(r.position)},
         {"direction", vec(r.direction)},
         {"L_p", vec(r.L_p)},
         {"shadows", r.shadows != 0}};
}
// The binary records leave out what their order implies; the export spells it out
// (marked "implied" in docs/trace-format.md): roles and y_p here, a pixel's place below.
static json scanline_json(const Trace& t, const ScanlineRecord& r) {
    const std::array<std::uint32_t, 3> role = scanline_roles(t, r);
    return {{"triangle", r.triangle},
            {"half", r.half == 0 ? "upper" : "lower"},
            {"role", {index(role[0]), index(role[1]), index(role[2])}},
            {"y", r.y},
            {"y_p", y_p(r)},
            {"w_a1", r.w_a1},
            {"w_a2", r.w_a2},
            {"w_b1", r.w_b1},
            {"w_b3", r.w_b3},
            {"x_a", r.x_a},
            {"x_b", r.x_b},
            {"z_a", r.z_a},
            {"z_b", r.z_b},
            {"I_a", vec(r.I_a)},
            {"I_b", vec(r.I_b)},
            {"K_t_a", r.K_t_a},
            {"K_t_b", r.K_t_b},
            {"first_pixel", r.first_pixel},
            {"first_x", r.first_x},
            {"pixel_count", r.pixel_count},
            {"first_lighting", index(r.first_lighting)}};
}
static json pixel_json(const Trace& t, std::uint32_t i) {
    const PixelRecord& r = t.pixels[i];
    const PixelPlace at = locate_pixel(t, i);
    return {{"scanline", index(at.scanline)},
            {"x", at.x},
            {"y", at.y},
            {"x_p", float(at.x) + 0.5f},
            {"depth_pass", (r.flags & PixelDepthPass) != 0},
            {"transparent", (r.flags & PixelTransparent) != 0},
            {"beyond_far", (r.flags & PixelBeyondFar) != 0},
            {"lit", (r.flags & PixelLit) != 0},
            {"z_p", r.z_p},
            {"I_p", vec(r.I_p)},
            {"lighting", index(at.lighting)},
            {"composite", index(at.composite)}};
}
static void to_json(json& j, const CompositeRecord& r) {
    j = {{"pixel", r.pixel}, {"L_b", vec(r.L_b)}, {"K_t", r.K_t}, {"L_t", vec(r.L_t)}};
}

template <class T, class A>
static json records(const std::vector<T, A>& v) {
    json a = json::array();
    for (const T& r : v) {
        json j;
        to_json(j, r);
        a.push_back(std::move(j));
    }
    return a;
}

// The export's own version: the records' fields as trace format 2 defined them. Format 3
// changed only how the binary file stores them (compressed), so the export stayed 2.
constexpr int kJsonVersion = 2;

static void write_json(const Trace& t, std::ostream& out);

void formats::export_trace_json(const Trace& t, std::ostream& out, std::uint64_t max_records) {
    // Every record written counts (a million triangles with few pixels is as large a document
    // as a million pixels), and is counted before any of the document is built.
    std::uint64_t records = 1;  // the header
    for_each_section(t, [&](std::uint32_t, const char*, const auto& v) { records += v.size(); });
    if (records > max_records)
        throw InputError(ErrorCode::LimitExceeded, "trace export",
                         std::to_string(records) + " records (" + std::to_string(t.pixels.size()) +
                             " of them pixels); JSON export stops at " +
                             std::to_string(max_records) +
                             " (trace a region with --region, or use the binary file)");
    try {
        write_json(t, out);
    } catch (const std::bad_alloc&) {
        throw InputError(ErrorCode::LimitExceeded, "trace export",
                         "the JSON of " + std::to_string(records) +
                             " records needs more memory than this machine has free (trace a "
                             "region with --region, or use the binary file)");
    }
}

// The document, built whole and written out.
static void write_json(const Trace& t, std::ostream& out) {
    const TraceHeader& h = t.header;
    json doc = {
        {"format", "shadelab-trace"},
        {"version", kJsonVersion},
        {"header",
         {{"width", h.width},
          {"height", h.height},
          {"shading", to_string(ShadingMode(h.shading))},
          {"light_count", h.light_count},
          {"eye", vec(h.eye)},
          {"level", to_string(TraceLevel(h.level))},
          {"region", {h.region[0], h.region[1], h.region[2], h.region[3]}},
          {"object_filter", index(h.object_filter)},
          {"triangle_filter", index(h.triangle_filter)},
          {"truncated", h.truncated != 0}}},
        {"materials", records(t.materials)},
        {"lights", records(t.lights)},
        {"objects", records(t.objects)},
        {"normals", records(t.normals)},
        {"contributions", records(t.contributions)},
        {"vertices", records(t.vertices)},
        {"lightings", records(t.lightings)},
        {"light_terms", records(t.light_terms)},
        {"triangles", records(t.triangles)},
        {"scanlines", json::array()},
        {"pixels", json::array()},
        {"composites", records(t.composites)},
    };
    for (const ScanlineRecord& r : t.scanlines) doc["scanlines"].push_back(scanline_json(t, r));
    for (std::uint32_t i = 0; i < t.pixels.size(); ++i) doc["pixels"].push_back(pixel_json(t, i));
    out << doc.dump(1) << '\n';
}

}  // namespace shadelab
