// Questions that hide what they ask and feedback that names what it asks: the feedback in
// the lecture's names (never a file's quantity such as I_vertex or model_L_d), a wrong
// channel and a sum with the ambient term recognised as slips (worked by hand), the
// derivation opening at the asked quantity, a lesson whose answer is in sight refused,
// `lesson show --step N` hiding the asked value and showing the question's own working.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "check.h"
#include "shadelab/course/concealment.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
#include "shadelab/course/step_text.h"
#include "shadelab/error.h"

namespace {

using Catch::Matchers::Contains;
using namespace shadelab;
using namespace shadelab::course;

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);
const std::filesystem::path kLessons = kRoot / "lessons/lessons";
const std::filesystem::path kData = kRoot / "tests/course/data";

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

}  // namespace

TEST_CASE("quiz feedback: quantities named as the lecture names them", "[lessons][quiz]") {
    struct Case {
        const char* file;
        std::size_t step;
        const char* internal;
        const char* en;
        const char* ja;
    };
    for (const Case& c :
         {Case{"09_normal_averaging.json", 2, "I_vertex", "I at vertex v", "頂点 v"},
          Case{"04_lambert.json", 3, "model_L_d", "expected L_d (r) = ", "正しくは L_d (r) = "},
          Case{"08_flat_mach_bands.json", 2, "lighting_evaluations",
               "the number of lighting evaluations", "照明計算の回数"}}) {
        INFO(c.file);
        const Lesson l = load_lesson(kLessons / c.file);
        const QuestionInstance q = pose(l, c.step);
        for (Language lang : {Language::English, Language::Japanese, Language::JapaneseEnglish}) {
            const std::string text = joined(grade(q, "123456", lang).lines);
            INFO(text);
            CHECK_THAT(text, !Contains(c.internal));
            CHECK_THAT(text, Contains(lang == Language::English ? c.en : c.ja));
        }
    }
}

TEST_CASE("quiz feedback: a wrong channel is a slip, worked by hand", "[lessons][quiz]") {
    // Lesson 10, step 5: I_p (r) at pixel (20, 14) = 0.860. By hand from the derivation's
    // numbers, I_p = I_a · 0.1196 + I_b · 0.8804 with I_a = (0.746, 0.499, 0.253) and
    // I_b = (0.875, 0.586, 0.297): the g channel is 0.499 · 0.1196 + 0.586 · 0.8804 = 0.5756,
    // the b channel 0.253 · 0.1196 + 0.297 · 0.8804 = 0.2917.
    const Lesson l = load_lesson(kLessons / "10_gouraud_triangle.json");
    const QuestionInstance q = pose(l, 4);
    CHECK(q.expected == Approx(0.860).margin(0.0005));
    const Feedback g = grade(q, "0.576", Language::English);
    CHECK_FALSE(g.correct);
    REQUIRE(g.slip);
    CHECK_THAT(g.slip->en, Contains("g channel"));
    CHECK(g.slip->value == Approx(0.499 * 0.1196 + 0.586 * 0.8804).margin(0.001));
    const Feedback b = grade(q, "0.292", Language::Japanese);
    REQUIRE(b.slip);
    CHECK_THAT(b.slip->ja, Contains("別のチャンネル (b"));
    CHECK(b.slip->value == Approx(0.253 * 0.1196 + 0.297 * 0.8804).margin(0.001));
}

TEST_CASE("quiz feedback: the derivation opens at the asked quantity", "[lessons][quiz]") {
    const Lesson l = load_lesson(kLessons / "10_gouraud_triangle.json");
    const QuestionInstance q = pose(l, 4);
    const std::vector<std::string> lines = grade(q, "0.761", Language::English).lines;
    std::size_t opens = lines.size(), whole = lines.size();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i] == "I_p (r), from the derivation:") opens = i;
        if (lines[i] == "the derivation:") whole = i;
    }
    REQUIRE(opens + 1 < lines.size());
    CHECK(opens < whole);
    CHECK(lines[opens + 1].rfind("  I_p = I_a (x_b − x_p)/(x_b − x_a)", 0) == 0);
    // Its last substitution ends at the value.
    CHECK_THAT(lines[opens + 2] + lines[opens + 3], Contains("= (0.860"));
}

TEST_CASE("lesson check: an answer of 0 or below 10 stated in words is found, a formula is not",
          "[lessons][quiz]") {
    // The shipped questions: 06/3 asks L_c (r) in shadow (0 by the 1/10 rule), 09/1 the face
    // count m at the pyramid's apex (4), 14/2 L_d (r) in shadow (0). Their old narrations and
    // title stated the answer; none of these has a telltale to search for.
    const QuestionInstance lc = pose(load_lesson(kLessons / "06_ambient.json"), 2);
    const QuestionInstance m = pose(load_lesson(kLessons / "09_normal_averaging.json"), 0);
    const QuestionInstance ld = pose(load_lesson(kLessons / "14_shadows.json"), 1);
    REQUIRE(lc.expected == Approx(0).margin(1e-9));
    REQUIRE(m.expected == 4);
    REQUIRE(ld.expected == Approx(0).margin(1e-9));
    REQUIRE(concealment_of(lc).telltales.empty());
    REQUIRE(concealment_of(m).telltales.empty());
    auto said = [](const std::string& text, const QuestionInstance& q) {
        return statement_in(text, q).value_or("");
    };
    CHECK(said("In shadow L_d = L_r = 0, so the 1/10 rule gives L_c = 0 too: the ambient", lc) ==
          "L_c = 0");
    CHECK(said("影の中では L_d = L_r = 0 なので、1/10 の規則では L_c も 0: 環境光が", lc) ==
          "L_c も 0");
    CHECK(said("The apex of the low pyramid, vertex 0, is shared by four triangles.", m) == "four");
    CHECK(said("低いピラミッドの頂点 0 は 4 つの三角形が共有する。", m) == "4 つ");
    CHECK(said("頂点 0 を共有する 4 面", m) == "4 面");
    CHECK(said("so m = 4 here", m) == "m = 4");
    CHECK(said("In shadow, L_d = L_r = 0.", ld) == "L_d = L_r = 0");
    CHECK(said("影の中では L_d ＝ 0.000。", ld) == "L_d ＝ 0.000");
    // What does not state it: the formulas, a coefficient, another value, another symbol,
    // the vertex's number, the count of something else.
    CHECK(said("L_c = (1/10)(L_d + L_r)", lc) == "");
    CHECK(said("L_c = 0.1 K_d: a constant", lc) == "");
    CHECK(said("L_c = 0.05 here", lc) == "");
    CHECK(said("L_cx = 0 and L_d = 0", lc) == "");
    CHECK(said("m at vertex 0 (the number of faces sharing it)?", m) == "");
    CHECK(said("the four spheres", ld) == "");
    CHECK(said("L_d = K_d · L_p · cos θ", ld) == "");
}

TEST_CASE("lesson check: a question whose answer would be visible is refused", "[lessons][quiz]") {
    // By hand (tests/CMakeLists.txt): under Gouraud, I(v2) = (0.941, 0.632, 0.322).
    // It loads (the window and `lesson show` can still open it), and `lesson check` refuses it.
    const Lesson l = load_lesson(kData / "answer_in_narration.json");
    CHECK_THROWS_WITH(check_answers_hidden(l),
                      Contains("answer_in_narration.json: /steps/0/narration: the answer (0.941) "
                               "would be visible while the question is open"));
    CHECK_THROWS_WITH(load_lesson(kData / "given_and_hidden.json"),
                      Contains("/steps/0/question/given: \"I\" is both given and hidden"));
}

TEST_CASE("lesson show --step: the asked value hidden, the question's own working shown",
          "[lessons][quiz]") {
    const Lesson l = load_lesson(kLessons / "10_gouraud_triangle.json");
    // Step 5 asks I_p (r) = 0.860: hidden in the derivation, the formula with its numbers kept.
    StepTextOptions o;
    const std::string open = joined(step_text(l, 4, o).lines);
    INFO(open);
    CHECK_THAT(open, !Contains("0.860"));
    CHECK_THAT(open,
               Contains("(0.746, 0.499, 0.253) · 0.1196 + (0.875, 0.586, 0.297) · 0.8804 = ?"));
    CHECK_THAT(open, Contains("given:"));
    o.answers = true;
    CHECK_THAT(joined(step_text(l, 4, o).lines), Contains("= (0.860, 0.576, 0.292)"));
    // Step 6 draws a new triangle: the working shown is that triangle's, whose I_p is the
    // question's answer (it showed the original triangle's).
    for (std::uint64_t attempt : {0u, 2u}) {
        o.attempt = attempt;
        const QuestionInstance q = pose(l, 5, attempt);
        const std::vector<std::string> lines = step_text(l, 5, o).lines;
        std::string working;
        for (const std::string& line : lines) {
            if (line == "Question:") break;
            working += line + "\n";
        }
        INFO(working);
        CHECK_THAT(working, Contains(format_number(float(q.expected), 3)));
    }
}

TEST_CASE("quiz feedback: the sum with the ambient term given for L_d is a slip, worked by hand",
          "[lessons][quiz]") {
    // Lesson 02, step 2: L_d (r) at the pixel. From its derivation's inputs, by hand:
    // L_d = K_d · L_p · cos θ = 0.7 · 1 · 0.855 = 0.5985, L_r = 0.1 · 1 · 0.808^5 = 0.0344,
    // L_c = 0.070 (constant): L_d + L_r + L_c = 0.703.
    const Lesson l = load_lesson(kLessons / "02_rendering_equation.json");
    const QuestionInstance q = pose(l, 1);
    CHECK(q.expected == Approx(0.7 * 0.855).margin(0.001));
    const double sum = 0.7 * 0.855 + 0.1 * std::pow(0.808, 5) + 0.070;
    const Feedback f = grade(q, "0.703", Language::English);
    CHECK_FALSE(f.correct);
    REQUIRE(f.slip);
    CHECK(f.slip->en == "the sum with the ambient term included");
    CHECK(f.slip->value == Approx(sum).margin(0.002));
    CHECK_THAT(joined(f.lines), Contains("L_d + L_r + L_c = 0.599 + 0.034 + 0.070"));
}
