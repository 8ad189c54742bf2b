// The trace: every step of a render, as plain records in the lecture's notation
// (docs/lecture.md §4.4).
// One flat vector per level; records refer to parents and children by index, so seeking to
// step k, to pixel (x, y) or to scanline y of triangle t is index arithmetic or a binary
// search, never a replay. Records are trivially copyable and padding-free: the binary trace
// file (visualizer/formats/trace_file) stores them as they are. docs/trace-format.md.
//
// Index of this file: [SECTION] records  [SECTION] the trace  [SECTION] recording sinks
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/lighting.h"
#include "shadelab/normals.h"
#include "shadelab/scene.h"

namespace shadelab {

inline constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// [SECTION] records --------------------------------------------------------------------------

// One object of the scene as drawn.
struct ObjectRecord {
    std::uint32_t object = 0;        // index in Scene::objects
    std::uint32_t shading = 0;       // ShadingMode
    std::uint32_t material = 0;      // index in Scene::materials
    std::uint32_t first_normal = 0;  // range in Trace::normals (one per mesh vertex)
    std::uint32_t normal_count = 0;
    std::uint32_t first_vertex = 0;  // range in Trace::vertices
    std::uint32_t vertex_count = 0;
    std::uint32_t first_triangle = 0;  // range in Trace::triangles
    std::uint32_t triangle_count = 0;
};

// One vertex-normal averaging, N_v = Σ N_i / m (docs/lecture.md §4.4.2 step 1).
struct NormalRecord {
    std::uint32_t object = 0;
    std::uint32_t vertex = 0;              // mesh vertex index
    std::uint32_t first_contribution = 0;  // range in Trace::contributions (m entries)
    std::uint32_t m = 0;
    glm::vec3 sum{0.0f};        // Σ w_i N_i
    float weight_sum = 0.0f;    // Σ w_i (= m for the plain mean)
    glm::vec3 N_v{0.0f};        // sum / weight_sum
    glm::vec3 unit{0.0f};       // the unit normal used
    std::uint32_t outcome = 0;  // NormalOutcome
};

// A vertex as the rasterizer uses it: world position, unit normal, screen position, and its
// lighting (I_1, I_2, I_3 of the lecture for Gouraud). Clipping makes extra vertices, on the
// near plane or the guard band; they have vertex = kNone and name the edge (clip_from →
// clip_to, at clip_t: in space for the near plane, in screen space for the guard band).
struct VertexRecord {
    std::uint32_t object = 0;
    std::uint32_t vertex = kNone;        // mesh vertex index, or kNone for a clip vertex
    glm::vec3 P{0.0f};                   // world position
    glm::vec3 N{0.0f};                   // unit normal (averaged or explicit)
    float x = 0.0f, y = 0.0f, z = 0.0f;  // screen position (pixels, y down) and depth (NDC z)
    glm::vec3 I{0.0f};                   // intensity (Gouraud: the local model; else unused)
    float K_t = 0.0f;                    // background weight for transparent materials
    std::uint32_t lighting = kNone;      // index in Trace::lightings (Gouraud), else kNone
    std::uint32_t clip_from = kNone;     // clip vertices: the edge's vertex records
    std::uint32_t clip_to = kNone;
    float clip_t = 0.0f;  // P = P_from + t (P_to − P_from)
};

// One evaluation of the local model (a vertex in Gouraud, a face in flat, a pixel in Phong).
// Its lights' terms are Trace::light_terms[k · light_count + i] for light i: every lighting
// evaluates every scene light, so the range is implied by the record's index k.
// LightingRecord and LightTermRecord have no member initialisers, so that a traced Phong batch
// can append them zeroed by one resize (a memset) and fill them lane by lane.
struct LightingRecord {
    glm::vec3 P;  // where the light and view vectors are taken
    glm::vec3 N;
    glm::vec3 V;
    glm::vec3 L_d;
    glm::vec3 L_r;
    glm::vec3 L_c;
    glm::vec3 L_surface;  // L_p' = L_d + L_r + L_c (before any compositing over L_b)
    float cos_beta;
    float K_t;
};

// One light's part of a LightingRecord, with its shadow test. The light's intensity L_p is in
// Trace::lights (it is the same at every point).
struct LightTermRecord {
    glm::vec3 L;
    glm::vec3 R;
    float cos_theta;
    float cos_alpha;
    float cos_n_alpha;
    glm::vec3 K_r;
    glm::vec3 L_d;
    glm::vec3 L_r;
    std::uint32_t shadow;  // ShadowResult
    float shadow_depth;    // the point's depth in the light's shadow map, as compared (moved
                           // by the normal offset, less the bias: Blocked iff > occluder)
    float occluder_depth;  // the nearest depth stored there
};

// A light of the scene as the render used it.
struct LightRecord {
    std::uint32_t type = 0;     // LightType
    glm::vec3 position{0.0f};   // point lights
    glm::vec3 direction{0.0f};  // directional: the direction the light travels
    glm::vec3 L_p{0.0f};        // intensity per channel
    std::uint32_t shadows = 0;  // 1 if it casts shadows
};
LightRecord to_record(const Light& l);

enum class ShadowResult : std::uint32_t {
    NotTested,   // the light casts no shadows (or faces away: cos θ <= 0)
    Lit,         // the shadow map sees this point: nothing in between
    Blocked,     // an occluder lies between the point and the light
    OutsideMap,  // the point is outside the light's shadow map: treated as lit
};

// The local model's terms as records and back: the one mapping between lighting.h and the
// trace. Filled in place (the records are appended zeroed and written field by field).
void fill_record(const LocalModel& m, glm::vec3 P, LightingRecord& out);
void fill_record(const LightTerms& t, ShadowResult shadow, float shadow_depth, float occluder_depth,
                 LightTermRecord& out);
LightTerms from_record(const LightTermRecord& r, glm::vec3 L_p);  // L_p: from the light table

enum class TriangleOutcome : std::uint32_t {
    Drawn,
    ZeroArea,      // its screen-space area is 0: no pixel centre can be inside
    BehindCamera,  // wholly in front of the near plane's far side (behind the eye)
    OffScreen,     // wholly beyond a guard line, far outside the image
};

// A (sub-)triangle set up for scanning. Its vertices sorted by screen y are top, middle,
// bottom; the upper half (y_top <= y_p < y_mid) has role 1 = top, 2 = middle, 3 = bottom,
// the lower half (y_mid <= y_p < y_bottom) has role 1 = bottom, 2 = middle, 3 = top: in both,
// vertex 1 is the one the two crossed edges share, as in the lecture's figure.
struct TriangleRecord {
    std::uint32_t object = 0;
    std::uint32_t triangle = 0;                  // mesh triangle index
    std::uint32_t clip_part = 0;                 // k: the (k + 1)-th triangle of a clip's fan
    std::uint32_t outcome = 0;                   // TriangleOutcome
    std::uint32_t shading = 0;                   // ShadingMode
    std::uint32_t v[3] = {kNone, kNone, kNone};  // vertex records, mesh order
    std::uint32_t top = kNone, mid = kNone, bottom = kNone;  // the same, sorted by y
    std::uint32_t lighting = kNone;                          // flat: the face's LightingRecord
    glm::vec3 I_flat{0.0f};                                  // flat: the face's intensity
    std::uint32_t first_scanline = 0;  // range in Trace::scanlines, in increasing y
    std::uint32_t scanline_count = 0;
    std::int32_t first_y = 0;       // pixel row of the first scanline
    std::uint32_t transparent = 0;  // 1 if composited over what lies behind
};

// One scanline y_p = y + 0.5 through one triangle half, with the terms of the lecture's
// formulas:
//   x_a = x_1 (y_p − y_2)/(y_1 − y_2) + x_2 (y_1 − y_p)/(y_1 − y_2)        (edge 1–2)
//   x_b = x_1 (y_p − y_3)/(y_1 − y_3) + x_3 (y_1 − y_p)/(y_1 − y_3)        (edge 1–3)
//   I_a, I_b the same with I in place of x (Gouraud), N_a, N_b (Phong), z_a, z_b (depth).
// The vertices playing 1, 2, 3 follow from the triangle and the half (scanline_roles), their
// y from the vertex records. Its pixels are the next `pixel_count` records, in increasing x
// from first_x; in Phong, the lit ones own the next LightingRecords from first_lighting on.
// 84 bytes: with the 20-byte pixels a whole Gouraud trace stays near 30 bytes per pixel.
struct ScanlineRecord {
    std::uint32_t triangle = 0;      // index in Trace::triangles
    std::uint16_t y = 0;             // pixel row (images are at most 8192 pixels a side)
    std::uint16_t half = 0;          // 0 upper, 1 lower
    float w_a1 = 0.0f, w_a2 = 0.0f;  // (y_p − y_2)/(y_1 − y_2), (y_1 − y_p)/(y_1 − y_2)
    float w_b1 = 0.0f, w_b3 = 0.0f;  // (y_p − y_3)/(y_1 − y_3), (y_1 − y_p)/(y_1 − y_3)
    float x_a = 0.0f, x_b = 0.0f;
    float z_a = 0.0f, z_b = 0.0f;
    glm::vec3 I_a{0.0f}, I_b{0.0f};  // Gouraud (flat: the face's I); Phong: N_a, N_b
    float K_t_a = 0.0f, K_t_b = 0.0f;
    std::uint32_t first_pixel = 0;  // its first pixel record: right after the previous scanline's
    std::uint16_t first_x = 0;      // the pixel column of that record
    std::uint16_t pixel_count = 0;  // its pixel records, one per column from first_x
    std::uint32_t first_lighting = kNone;  // Phong: the first lit pixel's LightingRecord
};

enum PixelFlags : std::uint32_t {
    PixelDepthPass = 1 << 0,    // nearer than what was there: written
    PixelTransparent = 1 << 1,  // composited: L = K_t L_b + (1 − K_t) I_p (a CompositeRecord)
    PixelBeyondFar = 1 << 2,    // depth beyond the far plane: not written
    PixelLit = 1 << 3,          // Phong: lit here (the scanline's next LightingRecord)
    PixelKnownFlags = (1 << 4) - 1,
};

// One pixel of a scanline span: x_p = x + 0.5, and
//   I_p = I_a (x_b − x_p)/(x_b − x_a) + I_b (x_p − x_a)/(x_b − x_a)     (Gouraud, flat)
//   N_p the same with N, then normalised and lit (Phong: see PixelLit).
// 20 bytes: its scanline, column, lighting and composite are implied by the records' order
// (locate_pixel), so the trace's largest level holds only what differs per pixel.
struct PixelRecord {
    std::uint32_t flags = 0;  // PixelFlags
    float z_p = 0.0f;         // interpolated depth (NDC z)
    glm::vec3 I_p{0.0f};      // the interpolated (Gouraud) or lit (Phong) intensity
};

// The composite of a transparent pixel: L_t = K_t · L_b + (1 − K_t) · I_p. In increasing
// `pixel` order (a binary search finds a pixel's).
struct CompositeRecord {
    std::uint32_t pixel = 0;  // its PixelRecord
    glm::vec3 L_b{0.0f};
    float K_t = 0.0f;
    glm::vec3 L_t{0.0f};
};

// A material as the render used it (so a trace file explains its numbers on its own).
struct MaterialRecord {
    glm::vec3 K_d{0.0f};
    glm::vec3 K_r{0.0f};
    std::uint32_t specular = 0;  // SpecularModel
    float n = 0.0f;
    std::uint32_t ambient = 0;  // AmbientMode
    float ambient_fraction = 0.0f;
    glm::vec3 ambient_constant{0.0f};
    std::uint32_t transparent = 0;
    float K_0 = 0.0f, K_1 = 0.0f, p = 0.0f;
};
MaterialRecord to_record(const Material& m);
Material from_record(const MaterialRecord& r);

// [SECTION] the trace ------------------------------------------------------------------------

enum class TraceLevel : std::uint32_t { Objects = 0, Triangles = 1, Scanlines = 2, Pixels = 3 };
std::string_view to_string(TraceLevel l);

// What to record. The defaults record everything.
struct TraceOptions {
    TraceLevel level = TraceLevel::Pixels;         // the finest level recorded
    int region_x0 = 0, region_y0 = 0;              // pixel region [x0, x1) × [y0, y1) of
    int region_x1 = 1 << 30, region_y1 = 1 << 30;  // scanlines and pixels recorded
    std::uint32_t object = kNone;                  // only this object (kNone: all)
    std::uint32_t triangle = kNone;                // only this mesh triangle (kNone: all)
    // The trace's memory: its vectors never hold more than this allocated, counting a
    // reallocation's old and new buffers together; recording stops (and says so) there.
    std::uint64_t max_bytes = 2ull << 30;
};

struct TraceHeader {
    std::uint32_t width = 0, height = 0;
    std::uint32_t shading = 0;  // the scene's ShadingMode (objects may override)
    std::uint32_t light_count = 0;
    glm::vec3 eye{0.0f};
    std::uint32_t level = 3;  // TraceLevel recorded
    std::int32_t region[4] = {0, 0, 0, 0};
    std::uint32_t object_filter = kNone, triangle_filter = kNone;
    std::uint32_t truncated = 0;  // 1 if max_bytes stopped the recording
};

// The allocator of the lighting records: a record appended with resize() is left for its
// writer to fill (all of its fields, always), not zeroed first. A Phong frame appends 176
// bytes of them per lit pixel; zeroing them before writing them was a seventh of a traced
// frame. Records are plain data, so the vectors are used as any std::vector.
template <class T>
struct RecordAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = RecordAllocator<U>;
    };
    RecordAllocator() = default;
    template <class U>
    RecordAllocator(const RecordAllocator<U>&) noexcept {}  // NOLINT: as std::allocator's
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;  // default-initialised: not zeroed
    }
    template <class U, class... A>
    void construct(U* p, A&&... a) {
        ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
};
template <class T>
using RecordVector = std::vector<T, RecordAllocator<T>>;

struct Trace {
    TraceHeader header;
    std::vector<MaterialRecord> materials;  // Scene::materials, in order
    std::vector<LightRecord> lights;        // Scene::lights, in order
    std::vector<ObjectRecord> objects;
    std::vector<NormalRecord> normals;
    std::vector<NormalContribution> contributions;
    std::vector<VertexRecord> vertices;
    RecordVector<LightingRecord> lightings;  // each filled by its writer (RecordAllocator)
    RecordVector<LightTermRecord> light_terms;
    std::vector<TriangleRecord> triangles;
    std::vector<ScanlineRecord> scanlines;
    std::vector<PixelRecord> pixels;
    std::vector<CompositeRecord> composites;

    std::uint64_t byte_size() const;  // the records' total size
    void clear();                     // empties every vector, keeping its memory for reuse
};

// Every record is plain data of 4-byte fields or pairs of 2-byte ones (no padding: trace.cpp
// checks each size), so the binary file is the memory image.
template <class T>
inline constexpr bool kPlainRecord =
    std::is_trivially_copyable_v<T>&& std::is_standard_layout_v<T> && sizeof(T) % 4 == 0;

// --- what the records' order implies (trace_query.cpp) ---
inline float y_p(const ScanlineRecord& s) {
    return float(s.y) + 0.5f;
}
// The vertex records playing 1, 2, 3 on this scanline: upper half 1 = top, 2 = middle,
// 3 = bottom; lower half 1 = bottom, 2 = middle, 3 = top.
std::array<std::uint32_t, 3> scanline_roles(const Trace& trace, const ScanlineRecord& s);
// Where pixel record i sits and what belongs to it. O(log scanlines) plus, for a Phong pixel,
// a count along its own span; never a replay.
struct PixelPlace {
    std::uint32_t scanline = kNone;
    int x = 0, y = 0;
    std::uint32_t lighting = kNone;   // PixelLit: its LightingRecord
    std::uint32_t composite = kNone;  // PixelTransparent: its CompositeRecord
};
PixelPlace locate_pixel(const Trace& trace, std::uint32_t pixel);
// The colour pixel record i writes: I_p, or L_t where a transparent surface was composited.
glm::vec3 written_colour(const Trace& trace, std::uint32_t pixel);
// Each depth-passing pixel record in the order written, as f(x, y, record): the last one at an
// (x, y) is what the image shows there.
template <class F>
void for_each_written_pixel(const Trace& trace, F&& f) {
    for (const ScanlineRecord& sl : trace.scanlines)
        for (std::uint32_t j = 0; j < sl.pixel_count; ++j) {
            const std::uint32_t i = sl.first_pixel + j;
            if (trace.pixels[i].flags & PixelDepthPass) f(int(sl.first_x + j), int(sl.y), i);
        }
}
// The light terms of lighting record k: light_terms[first_light_term(k) + i], i < light_count.
inline std::size_t first_light_term(const Trace& trace, std::uint32_t lighting) {
    return std::size_t(lighting) * trace.header.light_count;
}

// --- seeking (trace_query.cpp) ---
// The scanline of triangle record t at pixel row y, or nullopt: a binary search within the
// triangle's scanlines (O(log rows)).
std::optional<std::uint32_t> seek_scanline(const Trace& trace, std::uint32_t t, int y);
// Every pixel record at (x, y), in drawing order. O(log n) with the index.
struct PixelIndex {
    std::vector<std::uint64_t> keys;  // (y * width + x) << 32 | pixel record, sorted
};
PixelIndex make_pixel_index(const Trace& trace);
std::vector<std::uint32_t> seek_pixel(const Trace& trace, const PixelIndex& index, int x, int y);

// Where a line's numbers come from: one record of the trace, named by the vector that holds
// it (RecordKind::Pixels, 12 is trace.pixels[12]).
enum class RecordKind : std::uint8_t {
    None,
    Objects,
    Normals,
    Vertices,
    Lightings,
    LightTerms,
    Triangles,
    Scanlines,
    Pixels,
    Composites,
};
struct RecordRef {
    RecordKind kind = RecordKind::None;
    std::uint32_t index = kNone;
};

// --- steps named by meaning (step_names.cpp) ---
// A step of the render as a lesson, the player or a figure names it: "vertex 7 of object 1",
// "scanline y = 12 of triangle 3", "pixel (25, 19)", "the triangles of object 2".
struct StepName {
    enum class Kind { WholeObject, MeshVertex, MeshTriangle, Scanline, Pixel };
    Kind kind = Kind::Pixel;
    std::uint32_t object = 0;    // all but Pixel: the scene's object
    std::uint32_t vertex = 0;    // MeshVertex: the mesh vertex
    std::uint32_t triangle = 0;  // MeshTriangle, Scanline: the mesh triangle
    int x = 0, y = 0;            // Pixel: the pixel; Scanline: the row y
};
std::string to_string(const StepName& name);  // "scanline y = 12 of triangle 3 of object 1"
// The record a name points at: the ObjectRecord, the VertexRecord, the TriangleRecord (the
// first part, when clipping cut it), the ScanlineRecord, or the PixelRecord that decided
// pixel (x, y): the last one in drawing order that passed its depth test (else the last).
// Throws InputError(BadReference, place, …) saying what does not exist and what does:
//   "triangle 40 of object 1 is not in the trace; it holds triangles 0..23"
RecordRef find_step(const Trace& trace, const StepName& name, const std::string& place = "step");

// A clip vertex is made by at most the near plane and 4 guard lines in a row (5 levels);
// validate_trace refuses chains deeper than this, and readers that follow them stop here.
inline constexpr std::uint8_t kMaxClipDepth = 8;

// Checks every cross-reference; throws InputError(Corrupt, place, ...) on the first bad one
// (trace_validate.cpp).
void validate_trace(const Trace& trace, const std::string& place);

// One-line summaries for test failures and the CLI.
std::string to_string(const ScanlineRecord& s);
std::string to_string(const Trace& trace, std::uint32_t pixel);

// [SECTION] recording sinks ------------------------------------------------------------------
// The rasterizer hands every step to its sink through the hooks below, in drawing order, and
// never looks inside: each hook records the step or not (the sink's filters decide) and
// returns where to write the rest of the record, or nothing. The sink is a template
// parameter: NoTrace's hooks are empty inline functions that return nothing, so the
// untraced render compiles to the bare loop; TraceRecorder filters by TraceOptions (level,
// region, object, triangle, max bytes) and appends to a Trace. docs/architecture.md.

// Where to write one record: its address and its index in the trace, or nothing.
template <class T>
struct Slot {
    T* at = nullptr;
    std::uint32_t index = kNone;
    explicit operator bool() const { return at != nullptr; }
    T* operator->() const { return at; }
};
// A lighting's record and its light_count light terms (or a batch of them, in order).
struct LightingSlot {
    LightingRecord* at = nullptr;
    LightTermRecord* terms = nullptr;
    std::uint32_t index = kNone;
    explicit operator bool() const { return at != nullptr; }
};

struct NoTrace {
    static constexpr bool enabled = false;
    void begin_render(const Scene&, int, int, ShadingMode) {}
    void end_render() {}
    bool begin_object(std::uint32_t, ShadingMode, std::uint32_t) { return false; }
    void end_object() {}
    void normals(std::uint32_t, const NormalAveraging&) {}
    Slot<VertexRecord> vertex(std::uint32_t) { return {}; }
    VertexRecord* vertex_at(std::uint32_t) { return nullptr; }
    LightingSlot lighting(std::size_t = 1) { return {}; }
    void expect_lightings(std::int64_t) {}
    std::uint32_t lighting_count() const { return 0; }
    Slot<TriangleRecord> triangle(std::uint32_t, std::uint32_t) { return {}; }
    Slot<TriangleRecord> triangle(std::uint32_t, std::uint32_t, float, float, float, float) {
        return {};
    }
    Slot<ScanlineRecord> scanline(Slot<TriangleRecord>, int) { return {}; }
    Slot<PixelRecord> pixel(Slot<ScanlineRecord>, int, int) { return {}; }
    PixelRecord* pixel_at(std::uint32_t) { return nullptr; }
    void composite(std::uint32_t, glm::vec3, float, glm::vec3) {}
};

class TraceRecorder {
public:
    static constexpr bool enabled = true;
    explicit TraceRecorder(Trace& trace, TraceOptions options = {});

    // --- hooks, in the order the rasterizer calls them ---
    // The header, the materials and the lights; `shading` is the render's mode.
    void begin_render(const Scene& scene, int width, int height, ShadingMode shading);
    void end_render();  // notes whether max_bytes cut the recording
    // Is this object recorded? Until end_object, vertices, normals and lightings follow it.
    bool begin_object(std::uint32_t object, ShadingMode mode, std::uint32_t material);
    void end_object();
    void normals(std::uint32_t object, const NormalAveraging& averaging);
    Slot<VertexRecord> vertex(std::uint32_t object);  // a mesh or clip vertex, default fields
    VertexRecord* vertex_at(std::uint32_t index) { return &trace.vertices[index]; }
    // `count` lightings and their light terms, appended zeroed (a Phong batch takes several).
    LightingSlot lighting(std::size_t count = 1);
    // Lightings promised but not yet appended (Phong pixels waiting in the lanes): counted in
    // full(), so max_bytes cuts the trace where the plain per-pixel path would.
    void expect_lightings(std::int64_t count) { pending_lightings_ += count; }
    std::uint32_t lighting_count() const { return std::uint32_t(trace.lightings.size()); }
    // A triangle skipped before it reached the screen, or one on screen with this box.
    Slot<TriangleRecord> triangle(std::uint32_t object, std::uint32_t triangle);
    Slot<TriangleRecord> triangle(std::uint32_t object, std::uint32_t triangle, float x0, float y0,
                                  float x1, float y1);
    // Row y of the triangle just recorded (nothing when the triangle was not).
    Slot<ScanlineRecord> scanline(Slot<TriangleRecord> triangle, int y);
    // Pixel (x, y) of the scanline just recorded: asked for every pixel, so inline. Makes room
    // first for what the pixel may bring (a Phong pixel's lighting and light terms, a
    // transparent pixel's composite), so that those never find the budget spent.
    Slot<PixelRecord> pixel(Slot<ScanlineRecord> scanline, int x, int y) {
        if (!scanline || !wants_pixel(x, y) || !pixel_room()) return {};
        if (scanline->pixel_count == 0) scanline->first_x = std::uint16_t(x);  // region's edge
        ++scanline->pixel_count;
        const auto index = std::uint32_t(trace.pixels.size());
        return {&trace.pixels.emplace_back(), index};  // filled in place by the rasterizer
    }
    PixelRecord* pixel_at(std::uint32_t index) { return &trace.pixels[index]; }
    // The composite of pixel record `pixel`, the one just recorded (its room was made then).
    void composite(std::uint32_t pixel, glm::vec3 L_b, float K_t, glm::vec3 L_t) {
        trace.composites.push_back({pixel, L_b, K_t, L_t});
    }

    // --- the filters ---
    bool wants_object(std::uint32_t object) const;
    bool wants_triangle(std::uint32_t object, std::uint32_t triangle) const;
    // Does a triangle with this screen bounding box reach the traced region at all?
    bool wants_box(float x0, float y0, float x1, float y1) const;
    bool wants_scanline(int y) const;
    bool wants_pixel(int x, int y) const {
        return options.level >= TraceLevel::Pixels && x >= options.region_x0 &&
               x < options.region_x1 && y >= options.region_y0 && y < options.region_y1;
    }
    bool full() const;  // max_bytes reached: recording stopped
    // What the trace's vectors hold allocated: their capacities' bytes, and the header's. The
    // recorder keeps this, with the buffer a growing vector is leaving, within max_bytes.
    std::uint64_t capacity_bytes() const;

    Trace& trace;
    TraceOptions options;

private:
    // Room for one more pixel, and for what it may bring: the fast path inline.
    bool pixel_room() {
        const Trace& t = trace;
        const std::size_t lit =
            object_lit_ ? t.lightings.size() + std::size_t(pending_lightings_) + 1 : 0;
        if (t.pixels.size() < t.pixels.capacity() && lit <= t.lightings.capacity() &&
            lit * t.header.light_count <= t.light_terms.capacity() &&
            (!object_transparent_ || t.composites.size() < t.composites.capacity()))
            return true;
        return grow_for_pixel();
    }
    bool grow_for_pixel();
    // Makes v's capacity at least `need` records, growing it within max_bytes: to twice its
    // capacity, or less when the budget, with the old buffer still counted, allows less.
    // False (and recording stops) when even `need` does not fit.
    template <class T, class A>
    bool ensure(std::vector<T, A>& v, std::size_t need);

    std::uint32_t object_record_ = kNone;  // the object being drawn, when recorded
    bool object_lit_ = false;              // its pixels are lit one by one (Phong)
    bool object_transparent_ = false;      // its pixels are composited
    bool cut_ = false;                     // a record was refused: the budget is spent
    std::int64_t pending_lightings_ = 0;   // see expect_lightings
};

}  // namespace shadelab
