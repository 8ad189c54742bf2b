// What a grading suite (lessons/exercises/<name>/grade.cpp) is written with: the candidate's
// step functions (the student's), the reference ones, comparisons that say what was expected,
// what came and for which input, typical slips recognised with a hint tied to the formula,
// and the check that runs the candidate inside the rasterizer and compares the traces.
// Each TEST_CASE of a suite is one check: the grader (runner.cpp) runs it in its own process
// with a time limit (subprocess.h), so a crash, an exception or an endless loop fails that
// check alone. A check's tags: the exercise's name, its points ("[points=3]"), and
// kRenderCheckTag when it renders.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/vec3.hpp>

#include "shadelab/language.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"
#include "shadelab/slip.h"
#include "shadelab/steps.h"
#include "shadelab/trace_compare.h"

namespace shadelab::exercises {

// --- the exercise and its candidate ---------------------------------------------------------

struct ExerciseInfo {
    std::string name;  // the folder: lessons/exercises/<name>/
    std::string title_en, title_ja;
    std::string starter;                 // the file the student edits, e.g. "edge_I.cpp"
    std::vector<std::string> functions;  // the student's functions, as the starter names them
};
// Registers an exercise (at static initialisation, by SHADELAB_EXERCISE in its suite).
struct ExerciseRegistrar {
    explicit ExerciseRegistrar(ExerciseInfo info);
};
const std::vector<ExerciseInfo>& exercises();
const ExerciseInfo* find_exercise(const std::string& name);

// The table being graded: the student's entries, empty elsewhere (render takes the reference
// there). Set by the grader before the checks run.
const StepFunctions& candidate();
void set_candidate(const StepFunctions& table);
// Whether the graded file is the shipped starter as it was (`shadelab grade` compares them):
// then, and only then, a function that returns 0 is told it is still the starter.
void set_starter_unchanged(bool unchanged);
bool starter_unchanged();
inline const StepFunctions& reference() {
    return reference_steps();
}

// --- words ----------------------------------------------------------------------------------

void set_lang(Language lang);
// The text in the grader's language (ja+en: the Japanese, then the English on its own line).
std::string say(const std::string& en, const std::string& ja);

// Numbers as the feedback prints them: 6 significant digits, NaN and ∞ by name.
std::string show(float v);
std::string show(glm::vec3 v);
std::string show(const FaceNormal& f);
std::string show(EdgeWeights w);
std::string show(SpanWeights w);

// --- comparing ------------------------------------------------------------------------------

// Agreement within |got − want| <= 1e-5 + 1e-4 |want| per component; NaN never agrees. A
// float result may differ from the reference in its last bits when the student writes the
// same formula in another order: that is not an error.
bool close(float got, float want);
bool close(glm::vec3 got, glm::vec3 want);
bool close(const FaceNormal& got, const FaceNormal& want);
bool close(EdgeWeights got, EdgeWeights want);
bool close(SpanWeights got, SpanWeights want);
bool has_nan(float v);
bool has_nan(glm::vec3 v);
bool has_nan(const FaceNormal& f);
bool has_nan(EdgeWeights w);
bool has_nan(SpanWeights w);
bool is_zero(float v);  // every number 0: what the untouched starters return
bool is_zero(glm::vec3 v);
bool is_zero(const FaceNormal& f);
bool is_zero(EdgeWeights w);
bool is_zero(SpanWeights w);

// Collects the cases of one check. Each compare() is one case; a failing case is kept (the
// first few, with their inputs), and the slips whose result equals the student's are noted.
// A slip (slip.h) is the hint that points at the formula, {en, ja}; the suite binds what the
// slip computes, with the same signature as the student's function.
// finish() turns what failed into one message: how many cases failed, the first ones with
// expected and got, and the hint of the slip that explains them (or a general hint).
class Verdict {
public:
    Verdict(std::string what, std::vector<Slip> slips, std::string general_hint_en,
            std::string general_hint_ja);
    // One case. `slip_result(i)` gives what slip i returns for these inputs.
    template <class T, class SlipResult>
    bool compare(const std::string& inputs, const T& want, const T& got, SlipResult slip_result) {
        ++cases_;
        if (close(got, want)) return true;
        std::vector<bool> matches(slips_.size());
        for (std::size_t i = 0; i < slips_.size(); ++i) matches[i] = close(got, T(slip_result(i)));
        failed(inputs, show(want), show(got), has_nan(got), is_zero(got) && !is_zero(want),
               matches);
        return false;
    }
    template <class T>
    bool compare(const std::string& inputs, const T& want, const T& got) {
        return compare(inputs, want, got, [&](std::size_t) { return want; });
    }
    int failures() const { return failures_; }
    int cases() const { return cases_; }
    // The hint of the slip that matched most failing cases when it matched more than half of
    // them, else the general hint; empty when nothing failed.
    std::string hint() const;
    std::string message() const;  // what finish() reports
    void finish() const;          // FAIL_CHECK(message()) when a case failed, else SUCCEED

private:
    void failed(const std::string& inputs, const std::string& want, const std::string& got,
                bool nan, bool zero, const std::vector<bool>& matches);
    std::string what_;
    std::vector<Slip> slips_;
    std::string general_en_, general_ja_;
    std::vector<int> slip_matches_;
    std::vector<std::string> shown_;
    int cases_ = 0, failures_ = 0, nan_ = 0, zero_ = 0;
};

// --- inside the rasterizer ------------------------------------------------------------------

// The tag of a check that calls check_render: `--traces` runs these checks alone. In a suite,
// TEST_CASE("edge_I: inside the rasterizer …", "[edge_I][points=3][render]").
inline constexpr const char* kRenderCheckTag = "render";

// A lesson scene (lessons/scenes/<file>) as a check renders it.
struct RenderCase {
    std::string scene_file;  // "single_triangle.json"
    std::optional<ShadingMode> shading;
    int width = 0, height = 0;           // 0: the scene's size
    std::function<void(Scene&)> change;  // e.g. make a material transparent
    std::string change_en, change_ja;    // what `change` does, for the feedback
};
inline RenderCase lesson_case(std::string file, std::optional<ShadingMode> shading = {}) {
    RenderCase c;
    c.scene_file = std::move(file);
    c.shading = shading;
    return c;
}
Scene load_lesson_scene(const std::string& file);
// The case with every light `factor` times as bright (L_p ≠ 1, colours above 1 before the
// output's clamp): what a missing L_p or a clamp at 1 would get wrong.
RenderCase brighter(RenderCase c, float factor);

// Renders the case with the reference functions and with the candidate's (the reference for
// its empty entries), both traced, and compares the traces record by record in the order of
// the render's stages (normals, vertices, lightings, triangles, scanlines, pixels,
// composites, the image). On the first difference: FAIL_CHECK with where (object, triangle,
// scanline, pixel with their numbers), expected and got, the reference's derivation there,
// and `hint` (from the suite's slips). Returns whether the traces agreed.
bool check_render(const RenderCase& c, const std::string& hint);

// Where check_render writes, when the traces differ, the reference's image, the candidate's
// and the differing pixels side by side: `prefix` + the scene's name + ".png" (empty: none).
void set_image_prefix(const std::string& prefix);
// The picture written there is shadelab::side_by_side (trace_compare.h).

// The first difference between two traces of the same scene (compare_traces, trace_compare.h),
// as text in the grader's language (empty: none).
std::string first_trace_difference(const Trace& want, const Trace& got);

// Instead of comparing, check_render writes the traces of its renders for the visualizer:
// `prefix` + N + "-" + the scene's name + ".reference.sltrace" and ".student.sltrace", N the
// render case's number in the check (1, 2, …), the reference's written before the student's
// render starts. The student's table is `student`; the checks' own cases then run on the
// reference (candidate() is the reference), so that only the render runs the student's code.
void set_trace_output(const std::string& prefix, const StepFunctions& student);

// A random number source for generated cases: the same cases on every run (fixed seed).
class Cases {
public:
    explicit Cases(unsigned seed = 20060331u);
    float uniform(float lo, float hi);
    glm::vec3 unit();    // a random unit vector
    glm::vec3 colour();  // each channel in [0, 1]
private:
    unsigned long long state_;
};

}  // namespace shadelab::exercises

// Registers an exercise from its suite.
#define SHADELAB_EXERCISE_CAT2_(a, b) a##b
#define SHADELAB_EXERCISE_CAT_(a, b) SHADELAB_EXERCISE_CAT2_(a, b)
#define SHADELAB_EXERCISE(...)                                                    \
    static const ::shadelab::exercises::ExerciseRegistrar SHADELAB_EXERCISE_CAT_( \
        shadelab_exercise_, __LINE__)(::shadelab::exercises::ExerciseInfo{__VA_ARGS__})
