// Lessons: a guided walk through one section of the lecture, as data (docs/lesson-format.md).
// A lesson names a scene, a shading mode and trace options, then a sequence of steps; each
// step points into the trace by meaning (a StepName: "vertex 7 of object 1", "scanline
// y = 12 of triangle 3", "pixel (25, 19)", "the triangles of object 2"), may change the
// material or the light, switch the shading mode, ask for the comparison of the three modes
// or a row's profile, and may ask a question. Everything the student is told or asked is
// computed from the real render of the step's state: nothing numeric is stored by hand.
//
// Depends on shadelab::algorithms (the render, the trace, find_step, the derivations) and
// shadelab::formats (scene files); never on a window.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/derivation.h"
#include "shadelab/language.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab::course {

inline constexpr int kLessonFormatVersion = 1;  // the newest "shadelab_lesson" this build reads
inline constexpr std::uintmax_t kMaxLessonFileBytes = 4u << 20;  // 4 MiB of JSON
inline constexpr std::size_t kMaxLessonJsonDepth = 32;           // nested arrays and objects
inline constexpr std::size_t kMaxLessonSteps = 256;
// The longest lesson id: the progress file keeps one entry per id, and each entry stays small
// (its id, at most kMaxLessonSteps steps answered and attempts), so no lesson can make the
// file outgrow its reader (progress.h, kMaxProgressFileBytes).
inline constexpr std::size_t kMaxLessonIdBytes = 255;

// A text in both languages of the project. Both are required in a lesson file.
struct Text {
    std::string ja, en;
};
// The text in one language; ja+en gives the Japanese, a newline, then the English
// (Joined::Lines).
std::string pick(Language lang, const Text& t);

// A change to the scene a step makes; it stays in force for the following steps until
// another step changes the same thing. Unset fields change nothing.
struct Parameters {
    std::optional<std::uint32_t> material;  // only this material (index); none: every one
    std::optional<float> n;
    std::optional<glm::vec3> K_d, K_r;
    std::optional<AmbientMode> ambient;
    std::optional<float> ambient_fraction;
    std::optional<glm::vec3> ambient_constant;
    std::optional<bool> transparent;
    std::optional<float> K_0, K_1, p;
    std::optional<std::uint32_t> light;  // only this light (index); none: light 0
    std::optional<glm::vec3> light_position;
    std::optional<glm::vec3> L_p;
    std::optional<bool> shadows;  // the render's shadows on or off

    bool operator==(const Parameters&) const = default;  // every field, so a new one counts
};

// What a step shows beside its narration.
enum class Show {
    Image,       // the render of the step's state
    Comparison,  // the same scene under flat, Gouraud and Phong, with the lighting counts
    RowProfile,  // I_p along one pixel row (the step's `row`)
    Derivation,  // the derivation of the step's target (the default when it has one)
    PathTrace,   // the Monte Carlo estimate of the rendering equation beside the local model
};
std::string_view to_string(Show s);

// Random parameters a question draws from its seed (and the attempt number), so a student
// can practise on new numbers. Each range is [lo, hi]; unset: not drawn.
struct RandomSpec {
    std::uint64_t seed = 1;
    std::optional<std::array<float, 2>> n;                   // a whole n in [lo, hi]
    std::optional<std::array<float, 2>> K_d;                 // grey K_d
    std::optional<std::array<float, 2>> L_p;                 // grey L_p of the light
    std::optional<std::array<glm::vec3, 2>> light_position;  // a box
    std::optional<std::array<float, 2>> theta, alpha, beta;  // angle questions, degrees
    // A new triangle: the first triangle of this object gets vertices drawn from the box
    // (world space), redrawn until the step's target is covered.
    std::optional<std::uint32_t> triangle_object;
    std::array<glm::vec3, 2> triangle_box{glm::vec3(-1.0f), glm::vec3(1.0f)};
};

enum class QuestionKind { Number, Choice, Pixel };

// What a question asks for: a quantity of the step's target, read from the trace.
enum class Quantity {
    // Number, at a pixel: its I_p, or (a lit pixel: flat face, Phong pixel) a local-model term.
    I_p,
    cos_theta,
    cos_alpha,
    cos_n_alpha,
    L_d,
    L_r,
    L_c,
    K_t,
    L_t,
    // Number, at a Phong pixel: a component of N_p / |N_p|, the normal the pixel is lit with.
    N_p,
    // Number, at a scanline.
    x_a,
    x_b,
    I_a,
    I_b,
    // Number, at a scanline under Phong shading: a component of N_a or N_b.
    N_a,
    N_b,
    // Number, at a vertex: its intensity I (Gouraud), the face count m, a component of N_v.
    I_vertex,
    m,
    N_v,
    // Number, of the whole render: the count of local-model evaluations.
    lighting_evaluations,
    // Number, from angles (the classroom calculator; no target): local_model_from_angles.
    model_L_d,
    model_L_r,
    model_L_c,
    model_K_t,
    model_L,
    // Choice: which mesh vertex plays role 1, 2 or 3 on the target scanline.
    vertex_1,
    vertex_2,
    vertex_3,
    // Choice: which end of K_t is the more transparent one (K_0 at β = 0 or K_1 at β = 90°).
    transparent_end,
    // Choice: which shading mode evaluates the local model most often for this scene.
    costliest_mode,
    // Choice: is the target pixel in the shadow of light 0?
    in_shadow,
    // Choice: a conceptual question; its options, and which is right, are the lesson's own
    // (what happens if…, why…): nothing numeric, and each option says why it is or is not.
    conceptual,
    // Pixel: where the highlight is (the largest L_r of the object, Phong) or the brightest
    // pixel of the object.
    highlight,
    brightest,
};
std::string_view to_string(Quantity q);

// An option of a conceptual question: what the student picks, whether it is right, and why.
struct ConceptOption {
    std::string id;  // what the student types: "a", "b", …
    Text label;
    bool correct = false;
    Text why;  // said after the answer when this option was picked (and for the right one)
};

struct Question {
    QuestionKind kind = QuestionKind::Number;
    Text prompt;
    Quantity quantity = Quantity::I_p;
    char channel = 'r';        // r g b for colours, x y z for N_v
    float tolerance = 0.005f;  // number: |answer − expected| <= tolerance; pixel: in pixels
    std::optional<std::uint32_t> object;  // pixel questions: the object searched
    std::optional<RandomSpec> random;
    // Angle questions without `random`: the angles (degrees).
    float theta = 0.0f, alpha = 0.0f, beta = 0.0f;
    Text explanation;                    // optional: said after the answer, right or wrong
    std::vector<ConceptOption> options;  // quantity concept: 2 to 8 options, one of them right
    // While the question is open (concealment.h): the derivation lines hidden and those
    // given, by name; unset: the quantity's defaults.
    std::optional<std::vector<std::string>> hidden, given;
};

struct Step {
    Text title;  // optional
    Text narration;
    std::optional<StepName> target;
    std::string target_pointer;  // JSON pointer of the target, for messages
    Parameters set;
    std::optional<ShadingMode> shading;
    std::optional<Show> show;
    int row = -1;  // RowProfile's row; a Comparison's profile row when given
    std::optional<Question> question;
};

struct TraceSettings {
    TraceLevel level = TraceLevel::Pixels;
    std::optional<std::array<int, 4>> region;  // [x0, y0, x1, y1)
    std::optional<std::uint32_t> object;
};

struct Lesson {
    std::string file;  // as given, for messages
    std::string id;    // the file's stem unless given (bytes not UTF-8 as %XX)
    std::string section;
    Text title, summary;
    std::string scene_label;  // the scene's file, or "FILE: /scene" when inline
    Scene scene;              // as loaded, before any step's parameters
    std::optional<ShadingMode> shading;
    std::optional<std::array<int, 2>> image;  // width, height override
    bool shadows = true;
    TraceSettings trace;
    std::vector<Step> steps;
};

// The state the scene is in at a step: the lesson's scene with every `set` of steps 0..k
// applied, in the shading mode then in force.
struct StepState {
    Scene scene;
    RenderOptions options;
    TraceOptions trace;
};
StepState state_at(const Lesson& lesson, std::size_t step);
// Applies one step's parameters to a scene (throws InputError naming `place` when an index
// refers to nothing).
void apply(const Parameters& p, Scene& scene, RenderOptions& options, const std::string& place);

// A rendered step: the image, the trace, the counts, and the target's record.
struct Rendered {
    Image image;
    Trace trace;
    RenderStats stats;
};
Rendered render_state(const StepState& state);
// The first step whose state step `step` shares: a step that sets nothing and keeps the shading
// is in the state of the step before it, so both have one render (the lesson check renders
// such a run of steps once).
std::size_t state_origin(const Lesson& lesson, std::size_t step);
// How many renders render_state has made in this process (what a test of the sharing counts).
std::uint64_t render_state_count();

// Reads a lesson file, loads its scene (relative to the lesson's directory), and checks
// every step against the render of its state: each target must exist in the scene and in
// the trace, each question must have an answer source. Throws InputError with the file, the
// JSON pointer and the problem:
//   lessons/x.json: /steps/4/triangle: triangle 40 does not exist; the scene has 24
Lesson load_lesson(const std::filesystem::path& file, bool check = true);
// The same from text: `file_label` names it in messages, `base_dir` resolves the scene path.
// `check` false skips the rendering checks (the format alone).
Lesson parse_lesson(std::string_view json_text, const std::string& file_label,
                    const std::filesystem::path& base_dir, bool check = true);

// The lessons shipped with the source tree (lessons/lessons/*.json), sorted by name.
std::vector<std::filesystem::path> list_lessons(const std::filesystem::path& dir);

}  // namespace shadelab::course
