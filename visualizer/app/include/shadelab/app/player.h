// The step-through player's model, without a window: a trace loaded once (from a scene traced
// by the real rasterizer, or from a .sltrace file), the render as a sequence of steps in
// drawing order, and the state at step k as a function of (trace, k) alone. Stepping,
// seeking and scrubbing never copy the trace nor replay the render: the steps are index
// arithmetic over the trace's records (three prefix tables), and the image "pixels written so
// far" is kept incrementally, forwards by applying pixel records, backwards by asking the
// pixel index which record wrote each pixel before. The panels (player_*.cpp), the tests
// and the lessons all drive this class.
//
// The steps, in the order the rasterizer takes them (docs/lecture.md §4.4):
//   for each object:  the object, then one step per vertex-normal averaging N_v = Σ N_i / m,
//                     one per vertex (its lighting I_1, I_2, I_3 under Gouraud),
//   for each triangle: the triangle (flat: its one lighting), then each scanline y_p
//                     (x_a, x_b, I_a, I_b), then each pixel of that span (I_p, depth test).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shadelab/derivation.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab::app {

// The grains of stepping, coarsest first.
enum class Grain : std::uint8_t { Object, Normal, Vertex, Triangle, Scanline, Pixel };
inline constexpr int kGrainCount = 6;
const char* grain_name(Grain g);  // "object", "normal", "vertex", "triangle", "scanline", "pixel"
std::optional<Grain> parse_grain(std::string_view name);

// One step: what kind, and the record it shows (an index in the vector of that kind:
// Trace::objects, normals, vertices, triangles, scanlines, pixels).
struct Step {
    Grain kind = Grain::Object;
    std::uint32_t record = kNone;
    bool operator==(const Step&) const = default;
};

// Where step k is: the records that contain it (kNone where none does).
struct StepPlace {
    std::uint32_t object = kNone;    // ObjectRecord
    std::uint32_t normal = kNone;    // NormalRecord (normal steps)
    std::uint32_t vertex = kNone;    // VertexRecord (vertex steps)
    std::uint32_t triangle = kNone;  // TriangleRecord (triangle, scanline and pixel steps)
    std::uint32_t scanline = kNone;  // ScanlineRecord (scanline and pixel steps)
    std::uint32_t pixel = kNone;     // PixelRecord (pixel steps)
    bool operator==(const StepPlace&) const = default;
};

// The parameters a re-trace may change (Live parameters): the scene's own values are edited
// in place through scene(); these are the render's.
struct PlayerRenderSettings {
    std::optional<ShadingMode> shading;  // none: the scene's and objects' modes
    int width = 0, height = 0;           // 0: the scene's size
    bool shadows = true;
};

class Player {
public:
    Player();
    ~Player();
    Player(const Player&) = delete;
    Player& operator=(const Player&) = delete;

    // --- opening (each throws InputError naming the file and the problem, and then leaves
    // the player exactly as it was) ---
    // A scene file (JSON) or a trace file (.sltrace), told apart by their first bytes.
    // `label` names it in the window (default: the file's path).
    void open_file(const std::filesystem::path& file, std::string label = "");
    // A scene: traced now with the real rasterizer (algorithms `render` + TraceRecorder).
    void open_scene(Scene scene, std::string label);
    // A trace already made (a file's): no scene, so no re-trace.
    void open_trace(Trace trace, std::string label);
    bool empty() const { return !trace_; }
    const std::string& label() const { return label_; }  // the file (or what was opened)
    // Counts the traces installed (an opening, a re-trace): caches keyed on it know when the
    // trace changed under them.
    std::uint64_t generation() const { return generation_; }
    bool has_scene() const { return scene_ != nullptr; }

    // --- live parameters (scenes only) ---
    Scene& scene();  // edit, then retrace()
    PlayerRenderSettings& settings() { return settings_; }
    // Traces the scene again with the current values and seeks to the same place (the same
    // pixel, scanline, triangle or vertex) if it still exists, else to the same step number.
    // Throws InputError (the scene cannot be drawn so); the old trace is then kept.
    void retrace();
    double last_trace_ms() const { return last_trace_ms_; }

    // --- the steps ---
    std::uint64_t step_count() const { return total_; }
    std::uint64_t step_index() const { return k_; }
    void seek(std::uint64_t k);  // clamped to [0, step_count() − 1]
    // The next (dir > 0) or previous step of this grain; false (and no move) when none.
    bool step(Grain g, int dir);
    // The step k is, and where.
    Step step_at(std::uint64_t k) const;
    StepPlace place_at(std::uint64_t k) const;
    Step current() const { return step_at(k_); }
    StepPlace place() const { return place_at(k_); }
    // The step number of a record (objects, normals, vertices, triangles, scanlines, pixels);
    // nullopt for another kind or an index out of range.
    std::optional<std::uint64_t> step_of(RecordRef r) const;
    // Seeks to a step named by meaning ("triangle 3 of object 0", "pixel (20, 14)"), through
    // find_step; throws InputError (BadReference) saying what the trace holds instead.
    void seek_to(const StepName& name);
    // The current step named by meaning (what a lesson or a re-trace keeps).
    StepName current_name() const;
    // The steps of one grain (the records of that kind).
    std::uint64_t grain_count(Grain g) const;

    // --- what step k shows ---
    // The lecture's formulas of the current step with its numbers, from derivation.h (the
    // functions `shadelab trace show` prints): a normal step shows its N_v lines, a vertex
    // derive_vertex_lines, a flat triangle its lighting, a scanline derive_scanline_lines, a
    // pixel derive_pixel_lines.
    std::vector<DerivationLine> formula_lines(const DerivationOptions& o) const;
    // The image of the pixels written so far: RGB8, width × height, row-major from the top;
    // background where nothing is written yet. written_by(x, y): the pixel record that wrote
    // it (the last depth-passing one so far), kNone where none, outside the image or when empty.
    const std::vector<std::uint8_t>& image_rgb8() const { return rgb_; }
    const std::vector<std::uint8_t>& final_rgb8() const { return final_rgb_; }  // at the end
    glm::vec3 background() const { return background_; }  // linear, where nothing is drawn
    std::uint32_t written_by(int x, int y) const {
        if (x < 0 || y < 0 || std::uint32_t(x) >= w_ || std::uint32_t(y) >= h_) return kNone;
        return writer_[std::size_t(y) * w_ + x];
    }
    int width() const { return int(w_); }
    int height() const { return int(h_); }
    // Pixel records applied so far (those of steps ≤ k).
    std::uint32_t pixels_applied() const { return applied_; }
    // The rows [first, end) whose pixels changed since the last call (all of them after an
    // opening or a re-trace), for a display that uploads only what changed.
    std::pair<int, int> take_dirty_rows();

    // --- the inspector ---
    // Every pixel record at (x, y) in drawing order (hidden ones too); empty outside.
    std::vector<std::uint32_t> records_at(int x, int y) const;
    // The record that set (x, y)'s final colour (the last depth-passing one), or kNone.
    std::uint32_t final_writer(int x, int y) const;

    const Trace& trace() const { return *trace_; }
    const Image* rendered() const { return image_.get(); }  // scenes: the render's own image
    const RenderStats& stats() const { return stats_; }

private:
    struct Loaded;
    void install(std::unique_ptr<Loaded> next, const std::optional<StepName>& keep,
                 std::uint64_t fallback_k);
    void apply_forward(std::uint32_t to);
    void rewind(std::uint32_t to);
    void set_pixel_from(std::size_t xy, std::uint32_t record);
    std::uint32_t pixels_before(std::uint64_t k) const;  // pixel records of steps < k

    std::unique_ptr<Trace> trace_;
    std::unique_ptr<Scene> scene_;
    std::unique_ptr<Image> image_;
    RenderStats stats_;
    PlayerRenderSettings settings_;
    std::string label_;
    double last_trace_ms_ = 0.0;
    std::uint64_t generation_ = 0;
    glm::vec3 background_{0.0f};
    // Step tables: the first step of each object, triangle and scanline.
    std::vector<std::uint64_t> object_step_, triangle_step_, scanline_step_;
    const PixelIndex& pixel_index() const;
    mutable std::unique_ptr<PixelIndex> index_;  // made on first use: a sort of every pixel
    int dirty_y0_ = 0, dirty_y1_ = 0;
    std::uint64_t total_ = 0, k_ = 0;
    std::uint32_t w_ = 0, h_ = 0;
    std::uint32_t applied_ = 0;
    std::vector<std::uint32_t> writer_;  // per image pixel
    std::vector<std::uint8_t> rgb_, final_rgb_;
};

}  // namespace shadelab::app
