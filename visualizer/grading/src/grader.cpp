// The grading suites' toolkit (grader.h): the candidate, the words, comparisons with slips,
// and the render check that compares the candidate's trace with the reference's.
#include "shadelab/grading/grader.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "shadelab/derivation.h"
#include "shadelab/formats/image_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/trace.h"
#include "shadelab/trace_compare.h"

namespace shadelab::exercises {

// [SECTION] the exercise and its candidate ----------------------------------------------------

namespace {
std::vector<ExerciseInfo>& registry() {
    static std::vector<ExerciseInfo> list;
    return list;
}
StepFunctions& candidate_table() {
    static StepFunctions table{};
    return table;
}
std::string& image_prefix() {
    static std::string prefix;
    return prefix;
}
struct TraceOutput {
    std::string prefix;  // empty: check_render compares
    StepFunctions student{};
    int cases = 0;  // render cases written so far in this process
};
TraceOutput& trace_output() {
    static TraceOutput out;
    return out;
}
Language& lang_setting() {
    static Language lang = Language::English;
    return lang;
}
bool& starter_setting() {
    static bool unchanged = false;
    return unchanged;
}
}  // namespace

ExerciseRegistrar::ExerciseRegistrar(ExerciseInfo info) {
    registry().push_back(std::move(info));
    std::sort(registry().begin(), registry().end(),
              [](const ExerciseInfo& a, const ExerciseInfo& b) { return a.name < b.name; });
}

const std::vector<ExerciseInfo>& exercises() {
    return registry();
}

const ExerciseInfo* find_exercise(const std::string& name) {
    for (const ExerciseInfo& e : registry())
        if (e.name == name) return &e;
    return nullptr;
}

const StepFunctions& candidate() {
    return candidate_table();
}

void set_candidate(const StepFunctions& table) {
    candidate_table() = table;
}

void set_starter_unchanged(bool unchanged) {
    starter_setting() = unchanged;
}

bool starter_unchanged() {
    return starter_setting();
}

// [SECTION] words -----------------------------------------------------------------------------

void set_lang(Language lang) {
    lang_setting() = lang;
}

std::string say(const std::string& en, const std::string& ja) {
    return pick(lang_setting(), en, ja, Joined::Lines);
}

std::string show(float v) {
    return format_value(v);
}

std::string show(glm::vec3 v) {
    return format_value(v);
}

std::string show(const FaceNormal& f) {
    return "{cross " + show(f.cross) + ", area " + show(f.area) + ", unit " +
           (f.unit ? show(*f.unit) : std::string("none")) + "}";
}

std::string show(EdgeWeights w) {
    return "{w_1 " + show(w.w_1) + ", w_2 " + show(w.w_2) + "}";
}

std::string show(SpanWeights w) {
    return "{w_a " + show(w.w_a) + ", w_b " + show(w.w_b) + "}";
}

// [SECTION] comparing -------------------------------------------------------------------------

bool close(float got, float want) {
    return values_agree(want, got);
}
bool close(glm::vec3 got, glm::vec3 want) {
    return values_agree(want, got);
}
bool close(const FaceNormal& got, const FaceNormal& want) {
    if (!close(got.cross, want.cross) || !close(got.area, want.area)) return false;
    if (got.unit.has_value() != want.unit.has_value()) return false;
    return !want.unit || close(*got.unit, *want.unit);
}
bool close(EdgeWeights got, EdgeWeights want) {
    return close(got.w_1, want.w_1) && close(got.w_2, want.w_2);
}
bool close(SpanWeights got, SpanWeights want) {
    return close(got.w_a, want.w_a) && close(got.w_b, want.w_b);
}
bool has_nan(float v) {
    return std::isnan(v);
}
bool has_nan(glm::vec3 v) {
    return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z);
}
bool has_nan(const FaceNormal& f) {
    return has_nan(f.cross) || has_nan(f.area) || (f.unit && has_nan(*f.unit));
}
bool has_nan(EdgeWeights w) {
    return has_nan(w.w_1) || has_nan(w.w_2);
}
bool has_nan(SpanWeights w) {
    return has_nan(w.w_a) || has_nan(w.w_b);
}
bool is_zero(float v) {
    return v == 0.0f;
}
bool is_zero(glm::vec3 v) {
    return v == glm::vec3(0.0f);
}
bool is_zero(const FaceNormal& f) {
    return is_zero(f.cross) && f.area == 0.0f && (!f.unit || is_zero(*f.unit));
}
bool is_zero(EdgeWeights w) {
    return w.w_1 == 0.0f && w.w_2 == 0.0f;
}
bool is_zero(SpanWeights w) {
    return w.w_a == 0.0f && w.w_b == 0.0f;
}

Verdict::Verdict(std::string what, std::vector<Slip> slips, std::string general_hint_en,
                 std::string general_hint_ja)
    : what_(std::move(what)),
      slips_(std::move(slips)),
      general_en_(std::move(general_hint_en)),
      general_ja_(std::move(general_hint_ja)),
      slip_matches_(slips_.size(), 0) {}

void Verdict::failed(const std::string& inputs, const std::string& want, const std::string& got,
                     bool nan, bool zero, const std::vector<bool>& matches) {
    ++failures_;
    if (nan) ++nan_;
    if (zero) ++zero_;
    for (std::size_t i = 0; i < matches.size(); ++i)
        if (matches[i]) ++slip_matches_[i];
    if (shown_.size() < 3) {
        shown_.push_back(say("for ", "入力 ") + inputs + ":\n    " + say("expected ", "期待値 ") +
                         what_ + " = " + want + "\n    " + say("got      ", "結果   ") + what_ +
                         " = " + got);
    }
}

std::string Verdict::hint() const {
    if (failures_ == 0) return "";
    if (nan_ > 0 && nan_ == failures_)
        return say(
            "Your function returns NaN (not a number): look for a division by zero or "
            "the square root of a negative number.",
            "関数が NaN (非数) を返しています。0 での割り算や負の数の平方根を探してください。");
    if (zero_ > 0 && zero_ == failures_)
        return starter_unchanged()
                   ? say("Your function returns 0 wherever it is wrong: it is still the starter. "
                         "Write the formula where the comment says so.",
                         "間違っている所ではすべて 0 を返しています。まだスターターのままです。"
                         "コメントの場所に式を書いてください。")
                   : say("Your function returns 0 wherever it is wrong: look for an integer "
                         "division (1 / 2 is 0 in C++: write 1.0f / 2), a factor that is 0, or a "
                         "result that is never assigned.",
                         "間違っている所ではすべて 0 を返しています。整数の割り算 (C++ では "
                         "1 / 2 は 0。1.0f / 2 と書く)、0 になる因子、代入されない結果を"
                         "探してください。");
    // A slip's hint only when it explains most of the failing cases; else the general hint
    // (the cases shown above are the closest evidence).
    std::size_t best = slips_.size();
    int best_count = 0;
    for (std::size_t i = 0; i < slips_.size(); ++i) {
        if (slip_matches_[i] > best_count) best = i, best_count = slip_matches_[i];
    }
    if (best < slips_.size() && 2 * best_count > failures_)
        return say(slips_[best].en, slips_[best].ja);
    return say(general_en_, general_ja_);
}

std::string Verdict::message() const {
    if (failures_ == 0) return "";
    std::string m = what_ + ": " + std::to_string(failures_) + say(" of ", " / ") +
                    std::to_string(cases_) +
                    say(" cases differ from the reference.", " 件が参照解と異なります。") + "\n";
    for (const std::string& s : shown_) m += "  " + s + "\n";
    m += say("Hint: ", "ヒント: ") + hint();
    return m;
}

void Verdict::finish() const {
    if (failures_ > 0) {
        FAIL_CHECK(message());
    } else {
        SUCCEED(what_ + ": " + std::to_string(cases_) + " cases agree");
    }
}

Cases::Cases(unsigned seed) : state_(seed * 6364136223846793005ull + 1442695040888963407ull) {}

float Cases::uniform(float lo, float hi) {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    const double u = double(state_ >> 11) / double(1ull << 53);
    return lo + float(u) * (hi - lo);
}

glm::vec3 Cases::unit() {
    for (;;) {
        const glm::vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        const float l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
        if (l > 0.1f && l <= 1.0f) return v / l;
    }
}

glm::vec3 Cases::colour() {
    return {uniform(0, 1), uniform(0, 1), uniform(0, 1)};
}

// [SECTION] inside the rasterizer -------------------------------------------------------------

Scene load_lesson_scene(const std::string& file) {
    return formats::load_scene(std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons" / "scenes" /
                               file);
}

RenderCase brighter(RenderCase c, float factor) {
    const std::function<void(Scene&)> before = c.change;
    c.change = [before, factor](Scene& scene) {
        if (before) before(scene);
        for (Light& light : scene.lights) light.L_p *= factor;
    };
    char f[32];
    std::snprintf(f, sizeof f, "%g", double(factor));
    c.change_en +=
        std::string(c.change_en.empty() ? "" : ", ") + "every light " + f + " times as bright";
    c.change_ja +=
        std::string(c.change_ja.empty() ? "" : "、") + "すべての光源を " + f + " 倍の明るさに";
    return c;
}

namespace {

// Where the difference is, in the grader's words: the step's name with what places it.
std::string where_text(const TraceDifference& d) {
    if (d.record_count)
        return d.stage == CompareStage::Vertices ? say("the vertices", "頂点")
                                                 : say("the triangles", "三角形");
    switch (d.stage) {
        case CompareStage::VertexNormals:
        case CompareStage::Triangles:
            return to_string(*d.step);
        case CompareStage::Vertices:
            return d.step ? to_string(*d.step)
                          : "clip vertex record " + std::to_string(d.clip_vertex);
        case CompareStage::Scanlines:
            return to_string(*d.step) + " (y_p = " + show(d.y_p) + ", " +
                   (d.half ? say("lower half", "下半分") : say("upper half", "上半分")) + ")";
        case CompareStage::Pixels:
            return to_string(*d.step) + say(" of ", " (") + to_string(d.triangle) + say("", ")") +
                   ", x_p = " + show(d.x_p) + ", y_p = " + show(d.y_p);
    }
    return "";
}

// The derivation lines worth showing: at most `limit`, from the last lines (where the value
// at the difference is computed) back.
std::vector<std::string> tail(const std::vector<std::string>& lines, std::size_t limit) {
    if (lines.size() <= limit) return lines;
    return {lines.end() - std::ptrdiff_t(limit), lines.end()};
}

}  // namespace

std::string first_trace_difference(const Trace& want, const Trace& got) {
    const std::optional<TraceDifference> f = compare_traces(want, got);
    if (!f) return "";
    std::string m = say("The first difference is at ", "最初の違いは ") + where_text(*f) +
                    say("", " です") + " (" + std::string(to_string(f->stage)) + "; " +
                    std::to_string(f->differing_records) +
                    say(" records of that stage differ", " 件のレコードが異なる") + "):\n";
    for (std::size_t i = 0; i < f->fields.size() && i < 4; ++i) {
        const FieldDifference& d = f->fields[i];
        m += "  " + d.field + ": " + say("expected ", "期待値 ") + d.want +
             say(", got ", "、結果 ") + d.got + "\n";
    }
    if (f->fields.size() > 4)
        m += "  " + say("and ", "他に ") + std::to_string(f->fields.size() - 4) +
             say(" more values", " 個の値") + "\n";
    if (!f->derivation.empty()) {
        m += say("The reference computes it there as:", "参照解ではそこを次のように計算します:") +
             "\n";
        for (const std::string& line : tail(f->derivation, 14)) m += "    " + line + "\n";
    }
    return m;
}

void set_image_prefix(const std::string& prefix) {
    image_prefix() = prefix;
}

void set_trace_output(const std::string& prefix, const StepFunctions& student) {
    trace_output().prefix = prefix;
    trace_output().student = student;
    set_candidate(reference_steps());
}

namespace {

// The render case traced twice, each trace written as soon as it is made (trace mode).
void write_traces(const Scene& scene, const RenderOptions& options, const RenderCase& c) {
    TraceOutput& out = trace_output();
    const std::string base = out.prefix + std::to_string(++out.cases) + "-" +
                             std::filesystem::path(c.scene_file).stem().string();
    Image image;
    {
        Trace want;
        TraceRecorder recorder(want);
        render(scene, options, image, recorder);
        formats::write_trace(base + ".reference.sltrace", want);
    }
    RenderOptions student = options;
    student.steps = &out.student;
    Trace got;
    TraceRecorder recorder(got);
    render(scene, student, image, recorder);
    formats::write_trace(base + ".student.sltrace", got);
}

}  // namespace

bool check_render(const RenderCase& c, const std::string& hint) {
    Scene scene = load_lesson_scene(c.scene_file);
    if (c.change) c.change(scene);
    RenderOptions want_options;
    want_options.shading = c.shading;
    want_options.width = c.width;
    want_options.height = c.height;
    if (!trace_output().prefix.empty()) {
        write_traces(scene, want_options, c);
        SUCCEED("the traces of lessons/scenes/" + c.scene_file + " written");
        return true;
    }
    RenderOptions got_options = want_options;
    got_options.steps = &candidate();
    Trace want, got;
    Image want_image, got_image;
    {
        TraceRecorder recorder(want);
        render(scene, want_options, want_image, recorder);
    }
    {
        TraceRecorder recorder(got);
        render(scene, got_options, got_image, recorder);
    }
    std::string difference = first_trace_difference(want, got);
    if (difference.empty()) {
        // The traces agree; the image must too (the pixels' colours are the last step). The
        // count is differing_pixels', the one the side-by-side image and the window give.
        const std::vector<std::uint8_t> mask = differing_pixels(want_image.color, got_image.color);
        const std::size_t differing = std::size_t(std::count(mask.begin(), mask.end(), 1));
        const std::size_t first =
            std::size_t(std::find(mask.begin(), mask.end(), 1) - mask.begin());
        if (differing > 0) {
            const int x = int(first % std::size_t(want_image.width));
            const int y = int(first / std::size_t(want_image.width));
            difference = say("The image differs at ", "画像が異なります: ") + "pixel (" +
                         std::to_string(x) + ", " + std::to_string(y) +
                         "): " + say("expected ", "期待値 ") + show(want_image.color[first]) +
                         say(", got ", "、結果 ") + show(got_image.color[first]) + " (" +
                         std::to_string(differing) + say(" pixels differ)", " 画素)") + "\n";
        }
    }
    const std::string scene_text =
        "lessons/scenes/" + c.scene_file +
        (c.shading ? ", " + std::string(to_string(*c.shading)) : std::string()) +
        (c.width ? ", " + std::to_string(c.width) + " × " + std::to_string(c.height) : "") +
        (c.change ? ", " + say(c.change_en, c.change_ja) : "");
    if (difference.empty()) {
        SUCCEED("the traces of " + scene_text + " agree");
        return true;
    }
    if (!image_prefix().empty()) {
        std::size_t differing = 0;
        const Image both = side_by_side(want_image, got_image, &differing);
        const std::string file =
            image_prefix() + std::filesystem::path(c.scene_file).stem().string() + ".png";
        try {
            formats::write_png(file, both);
            difference += say("Side by side (the reference | yours | the ",
                              "並べた画像 (参照解 | あなた | 異なる画素 ") +
                          std::to_string(differing) +
                          say(" differing pixels in magenta): ", " 個をマゼンタで): ") + file +
                          "\n";
        } catch (const std::exception& e) {
            difference += e.what() + std::string("\n");
        }
    }
    FAIL_CHECK(
        say("Your function inside the rasterizer, rendering ", "ラスタライザの中のあなたの関数 (") +
        scene_text + say(":", " の描画):") + "\n" + difference +
        (hint.empty() ? "" : say("Hint: ", "ヒント: ") + hint));
    return false;
}

}  // namespace shadelab::exercises
