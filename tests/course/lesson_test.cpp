// Lessons (visualizer/course): every shipped lesson loads, traces its scene and is walked
// to its end, each question answered right and wrong; the bad lessons give located errors;
// the answers and slips of a few questions are worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "check.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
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

// A wrong answer of the question's kind, well outside its tolerance.
std::string wrong_answer(const QuestionInstance& q) {
    switch (q.question.kind) {
        case QuestionKind::Number: {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.6g", q.expected + 10.0 * q.question.tolerance + 0.5);
            return buf;
        }
        case QuestionKind::Choice:
            return q.choices[(q.correct_choice + 1) % q.choices.size()].id;
        case QuestionKind::Pixel:
            return std::to_string(q.x + int(q.question.tolerance) + 10) + "," + std::to_string(q.y);
    }
    return "";
}

// Walks a lesson to its end as a student would: every step's state rendered and its target
// found; every question posed (as written and as a second practice draw), answered with the
// computed answer (accepted) and with a wrong one (rejected, with the expected value).
void walk(const Lesson& lesson, std::size_t& questions) {
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        INFO(lesson.file << " step " << k + 1);
        const Step& step = lesson.steps[k];
        const StepState state = state_at(lesson, k);
        const Rendered r = render_state(state);
        CHECK(r.image.width == state.scene.width);
        if (step.target) {
            const RecordRef ref = find_step(r.trace, *step.target);
            CHECK_FALSE(derivation_text(r, ref, Language::English).empty());
            CHECK_FALSE(derivation_text(r, ref, Language::Japanese).empty());
        }
        if (!step.question) continue;
        for (std::uint64_t attempt : {0u, 1u}) {
            const QuestionInstance q = pose(lesson, k, attempt);
            INFO("attempt " << attempt << ", answer " << answer_text(q));
            ++questions;
            const Feedback right = grade(q, answer_text(q), Language::English);
            CHECK(right.correct);
            CHECK_THAT(right.lines.at(0), Contains("correct"));
            const Feedback wrong = grade(q, wrong_answer(q), Language::English);
            CHECK_FALSE(wrong.correct);
            CHECK_THAT(wrong.lines.at(0), Contains("expected"));
            const Feedback wrong_ja = grade(q, wrong_answer(q), Language::Japanese);
            CHECK_THAT(wrong_ja.lines.at(0), Contains("正しくは"));
            // The same question drawn twice is the same question.
            CHECK(answer_text(pose(lesson, k, attempt)) == answer_text(q));
        }
    }
}

TEST_CASE("every shipped lesson loads, traces its scene and is walked to its end", "[lessons]") {
    const auto files = list_lessons(kLessons);
    // One per section of the chapter (docs/lesson-format.md lists them).
    REQUIRE(files.size() == 15);
    std::size_t questions = 0;
    for (const auto& file : files) {
        const Lesson lesson = load_lesson(file);
        CHECK_FALSE(lesson.title.ja.empty());
        CHECK_FALSE(lesson.title.en.empty());
        for (const Step& s : lesson.steps) {
            CHECK_FALSE(s.narration.ja.empty());
            CHECK_FALSE(s.narration.en.empty());
        }
        walk(lesson, questions);
    }
    CHECK(questions >= 2 * 40);  // 43 questions in the shipped lessons, two draws each
}

TEST_CASE("the authoring guide's lesson, written from the guide alone, loads and runs",
          "[lessons]") {
    const Lesson lesson = load_lesson(kRoot / "tests/course/data/guide_lesson.json");
    std::size_t questions = 0;
    walk(lesson, questions);
    CHECK(questions >= 2);
}

// Each bad lesson: its error code, its place (file and JSON pointer) and its message.
void check_error(const std::string& file, ErrorCode code, const std::string& place,
                 const std::string& message) {
    INFO(file);
    try {
        (void)load_lesson(kData / file);
        FAIL("no error for " << file);
    } catch (const InputError& e) {
        CHECK(e.code() == code);
        CHECK_THAT(e.place(), Contains(file) && Contains(place));
        CHECK_THAT(e.message(), Contains(message));
    }
}

TEST_CASE("bad lessons give located errors", "[lessons][errors]") {
    check_error("bad_reference.json", ErrorCode::BadReference, ": /steps/1/triangle",
                "triangle 40 does not exist; the scene has 1");
    check_error("row_not_crossed.json", ErrorCode::BadReference, ": /steps/0/scanline",
                "it holds the triangle's rows");
    check_error("missing_scene.json", ErrorCode::MissingFile, ": /scene",
                "the scene file \"no_such_scene.json\" does not exist");
    check_error("no_answer_source.json", ErrorCode::MissingKey, ": /steps/0/question/quantity",
                "the quantity the answer is computed from");
    check_error("wrong_target.json", ErrorCode::MissingKey, ": /steps/0/question/quantity",
                "no answer source: I_a is read from a scanline target");
    check_error("unknown_key.json", ErrorCode::UnknownKey, ": /steps/0/pixle",
                "(did you mean \"pixel\"?)");
    check_error("newer_version.json", ErrorCode::UnsupportedVersion, ": /shadelab_lesson",
                "version 2 is newer than this build reads");
    check_error("gouraud_pixel_term.json", ErrorCode::BadReference, "/steps/0/question",
                "is not lit on its own under gouraud shading");
    // A key given twice is refused, not silently the last one.
    CHECK_THROWS_WITH(
        parse_lesson(R"({"shadelab_lesson": 1, "steps": [{"pixel": [1, 2], "pixel": [3, 4]}]})",
                     "twice.json", kData),
        // The second "pixel" opens at byte 51 of the line: column 52.
        Contains("twice.json:1:52: duplicate key \"pixel\" in /steps/0 (first at line 1)"));
    // JSON syntax and nesting: the line and column.
    CHECK_THROWS_WITH(parse_lesson("{\"shadelab_lesson\": 1,,}", "x.json", kData),
                      Contains("x.json:1:") && Contains("JSON syntax error"));
    CHECK_THROWS_WITH(parse_lesson(std::string(40, '[') + std::string(40, ']'), "deep.json", kData),
                      Contains("deep.json:1:33") && Contains("nested deeper than 32"));
}

TEST_CASE("normal averaging at the pyramid's apex, worked by hand", "[lessons][hand]") {
    // normal_fan.json: apex v0 = (0, 0.5, 0), base (∓1, 0, ±1). The four faces' normals,
    // (p_2 − p_1) × (p_3 − p_1), e.g. [0, 1, 2]: (−1, −0.5, 1) × (1, −0.5, 1) = (0, 2, 1);
    // the others by symmetry (1, 2, 0), (0, 2, −1), (−1, 2, 0); each of length √5.
    //   Σ N_i = (0, 8/√5, 0) = (0, 3.5777, 0),  m = 4,  N_v = Σ N_i / m = (0, 0.8944, 0).
    // Lit with N = (0, 1, 0), V = (0, 1, 0) (orthographic, from above), the directional light
    // travelling (−0.3, −1, −0.2): L = (0.3, 1, 0.2)/1.06301 = (0.28222, 0.94072, 0.18814),
    //   cos θ = 0.94072, R = (−0.28222, 0.94072, −0.18814), cos α = 0.94072, n = 5:
    //   cos^5 α = 0.73672; L_d = 0.8 · 0.94072 = 0.75258, L_r = 0.2 · 0.73672 = 0.14734,
    //   L_c = 0.1 (L_d + L_r) = 0.08999, I = 0.98991.
    const Lesson lesson = load_lesson(kLessons / "09_normal_averaging.json");
    const QuestionInstance m = pose(lesson, 0);
    CHECK(m.expected == 4.0);
    const QuestionInstance n_v = pose(lesson, 1);
    CHECK(n_v.expected == Approx(2.0 / std::sqrt(5.0)).margin(1e-5));
    // The slip "no division by m" gives Σ N_i: 8/√5 = 3.5777.
    const Feedback f = grade(n_v, "3.578", Language::English);
    CHECK_FALSE(f.correct);
    REQUIRE(f.slip);
    CHECK(f.slip->en == "no division by m");
    CHECK(f.slip->value == Approx(8.0 / std::sqrt(5.0)).margin(1e-4));
    CHECK(grade(n_v, "0.894", Language::English).correct);
    const QuestionInstance I = pose(lesson, 2);
    CHECK(I.expected == Approx(0.98991).margin(2e-5));
    // Vertex 1 = (−1, 0, 1) is in faces [0, 1, 2] and [0, 4, 1]:
    //   N_v = ((0, 2, 1) + (−1, 2, 0)) / (2√5) = (−0.2236, 0.8944, 0.2236).
    CHECK(pose(lesson, 3).expected == Approx(1.0 / (2.0 * std::sqrt(5.0))).margin(1e-5));
}

TEST_CASE("the N_v-not-normalised slip: the mean, or the given normal, as it is, worked by hand",
          "[lessons][hand]") {
    // Lesson 09, vertex 0 (the working above): the slip lights the apex with the mean
    // N_v = Σ N_i / m = (0, 0.89443, 0) itself, |N_v| = 0.8944 (not with Σ N_i = (0, 3.5777, 0)):
    //   cos θ = N_v·L = 0.89443 · 0.94072 = 0.84141,
    //   R = 2 (N_v·L) N_v − L = (−0.28222, 1.50515 − 0.94072, −0.18814), cos α = 0.56443,
    //   cos^5 α = 0.057288; L_d = 0.8 · 0.84141 = 0.67313, L_r = 0.2 · 0.057288 = 0.011458,
    //   I = 1.1 (L_d + L_r) = 0.75304.
    // (Σ N_i would give cos α = 23.142 and I ≈ 1.46 · 10^6.)
    const Lesson fan = load_lesson(kLessons / "09_normal_averaging.json");
    const QuestionInstance apex = pose(fan, 2);
    const Feedback f = grade(apex, "0.753", Language::English);
    CHECK_FALSE(f.correct);
    REQUIRE(f.slip);
    CHECK(f.slip->en == "N_v not normalised");
    CHECK(f.slip->value == Approx(0.75304).margin(2e-5));
    CHECK_THAT(f.slip->formula, Contains("|N_v| = 0.8944"));
    // Lesson 10, vertex v2 of single_triangle.json: no faces are averaged, N_v is the scene's
    // normal (0, 0.7, 1) as written, |N_v| = 1.2207. L = (−0.3, 0.4, 1)/√1.25 = (−0.26833,
    // 0.35777, 0.89443), V = (0, 0, 1), K_d = 0.9 (r), K_r = 0.4, n = 8:
    //   cos θ = 0.7 · 0.35777 + 0.89443 = 1.14487 (more than 1: the tell-tale of the slip),
    //   R = 2 · 1.14487 · (0, 0.7, 1) − L = (0.26833, 1.24504, 1.39531), cos α = 1.39531,
    //   cos^8 α = 14.367; L_d = 0.9 · 1.14487 = 1.03038, L_r = 0.4 · 14.367 = 5.74668,
    //   I = 1.1 (L_d + L_r) = 7.45476 — against 0.94128 with the unit N.
    const Lesson gouraud = load_lesson(kLessons / "10_gouraud_triangle.json");
    const QuestionInstance v2 = pose(gouraud, 0);
    CHECK(v2.expected == Approx(0.94128).margin(2e-5));
    const Feedback g = grade(v2, "7.45", Language::English);
    REQUIRE(g.slip);
    CHECK(g.slip->en == "N_v not normalised");
    CHECK(g.slip->value == Approx(7.45476).margin(2e-4));
    CHECK_THAT(g.slip->formula, Contains("|N_v| = 1.2207"));
}

TEST_CASE("I_p on the one triangle, and the swapped-weights slip, worked by hand",
          "[lessons][hand]") {
    // tests/CMakeLists.txt works pixel (20, 14) of single_triangle.json out by hand:
    //   I_a = 0.746, I_b = 0.875 (r), x_a = 33.067, x_b = 18.793, x_p = 20.5,
    //   (x_b − x_p)/(x_b − x_a) = 0.1196, (x_p − x_a)/(x_b − x_a) = 0.8804,
    //   I_p = 0.746 · 0.1196 + 0.875 · 0.8804 = 0.860.
    // Swapping the weights gives 0.746 · 0.8804 + 0.875 · 0.1196 = 0.761.
    const Lesson lesson = load_lesson(kLessons / "10_gouraud_triangle.json");
    const QuestionInstance q = pose(lesson, 4);
    CHECK(q.expected == Approx(0.860).margin(0.001));
    const Feedback f = grade(q, "0.761", Language::English);
    CHECK_FALSE(f.correct);
    REQUIRE(f.slip);
    CHECK(f.slip->en == "the two weights swapped");
    CHECK(f.slip->value == Approx(0.761).margin(0.001));
    CHECK_THAT(joined(f.lines), Contains("I_p = I_a (x_b − x_p)/(x_b − x_a)"));
    // x_a (step 3) and the choice of vertex 1 (step 2: v2, the top vertex, upper half).
    CHECK(pose(lesson, 2).expected == Approx(33.067).margin(0.001));
    const QuestionInstance v1 = pose(lesson, 1);
    CHECK(answer_text(v1) == "v2");
    CHECK_FALSE(grade(v1, "v1", Language::English).correct);
    CHECK(grade(v1, "3", Language::English).correct);  // the third choice, v2, by its number
}

TEST_CASE("a degree/radian mix-up is recognised, on an inline scene", "[lessons][hand]") {
    // θ = 45°, K_d = 0.8 (r), L_p = 1: L_d = 0.8 · cos 45° = 0.8 · 0.70711 = 0.56569.
    // In radian mode a calculator gives cos(45) = 0.52532: 0.8 · 0.52532 = 0.42026.
    const std::string text = R"({
      "shadelab_lesson": 1,
      "title": {"ja": "角度", "en": "Angles"},
      "scene": {"format": "shadelab-scene", "version": 1,
                "lights": [{"type": "point", "position": [1, 1, 4], "shadows": false}],
                "materials": [{"name": "m", "K_d": 0.8, "K_r": 0.5, "n": 10}],
                "objects": [{"type": "sphere", "centre": [0, 0, 0], "radius": 1}]},
      "steps": [{"narration": {"ja": "θ = 45°", "en": "θ = 45°"},
                 "question": {"kind": "number", "quantity": "model_L_d",
                              "prompt": {"ja": "L_d は?", "en": "L_d?"},
                              "angles": {"theta": 45}}}]
    })";
    const Lesson lesson = parse_lesson(text, "angles.json", kLessons);
    const QuestionInstance q = pose(lesson, 0);
    CHECK(q.expected == Approx(0.56569).margin(1e-5));
    const Feedback f = grade(q, "0.420", Language::English);
    REQUIRE(f.slip);
    CHECK(f.slip->en == "degrees taken as radians");
    CHECK(f.slip->value == Approx(0.42026).margin(1e-4));
    // The slip's formula with its numbers: K_d, L_p and the calculator's cosine.
    CHECK(f.slip->formula == "L_d = K_d · L_p · cos(45 rad) = 0.800 · 1.000 · 0.525");
    CHECK(grade(q, "0.566", Language::English).correct);
    CHECK_THROWS_AS(grade(q, "zero", Language::English), InputError);
}

TEST_CASE("an answer that is not of the question's kind is refused in one language at a time",
          "[lessons][errors]") {
    auto refusal = [](const QuestionInstance& q, const std::string& answer, Language lang) {
        try {
            grade(q, answer, lang);
        } catch (const InputError& e) {
            CHECK(e.code() == ErrorCode::BadArgument);
            CHECK(e.place() == "answer");
            return e.message();
        }
        FAIL("\"" << answer << "\" was graded");
        return std::string();
    };
    // The Japanese message holds no English word: once the echoed answer is taken out, no
    // Latin letter is left but the x, y of a pixel and a choice's id.
    auto latin_letters = [](std::string text, const std::string& answer) {
        text.erase(text.find(answer), answer.size());
        std::string letters;
        for (const char c : text)
            if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) letters += c;
        return letters;
    };
    const Lesson gouraud = load_lesson(kLessons / "10_gouraud_triangle.json");
    const QuestionInstance number = pose(gouraud, 4), choice = pose(gouraud, 1);
    const QuestionInstance pixel = pose(load_lesson(kLessons / "05_phong_specular.json"), 3);
    REQUIRE(number.question.kind == QuestionKind::Number);
    REQUIRE(choice.question.kind == QuestionKind::Choice);
    REQUIRE(pixel.question.kind == QuestionKind::Pixel);

    CHECK(refusal(number, "abc", Language::English) == "expected a number, got \"abc\"");
    const std::string number_ja = refusal(number, "abc", Language::Japanese);
    CHECK(number_ja == "数値を入力してください（入力: \"abc\"）");
    CHECK(latin_letters(number_ja, "abc").empty());
    CHECK(refusal(number, "", Language::English) == "expected a number, got \"\"");
    CHECK(refusal(number, "abc", Language::JapaneseEnglish) ==
          number_ja + "\nexpected a number, got \"abc\"");

    CHECK(refusal(choice, "v9", Language::English) == "expected one of v0, v1, v2, got \"v9\"");
    const std::string choice_ja = refusal(choice, "v9", Language::Japanese);
    CHECK(choice_ja == "v0, v1, v2 のいずれかを入力してください（入力: \"v9\"）");
    CHECK(latin_letters(choice_ja, "v9") == "vvv");  // the ids v0, v1, v2

    CHECK(refusal(pixel, "12", Language::English) == "expected a pixel x,y, got \"12\"");
    const std::string pixel_ja = refusal(pixel, "12", Language::Japanese);
    CHECK(pixel_ja == "画素の座標「x,y」を入力してください（入力: \"12\"）");
    CHECK(latin_letters(pixel_ja, "12") == "xy");
    CHECK(refusal(pixel, "1,2z", Language::Japanese) ==
          "画素の座標「x,y」を入力してください（入力: \"1,2z\"）");
}

TEST_CASE("random parameters: the same seed and attempt give the same question, others differ",
          "[lessons][random]") {
    const Lesson lesson = load_lesson(kLessons / "05_phong_specular.json");
    const QuestionInstance a = pose(lesson, 4, 0), b = pose(lesson, 4, 0), c = pose(lesson, 4, 1);
    CHECK(a.drawn == b.drawn);
    CHECK(a.expected == b.expected);
    CHECK(a.drawn != c.drawn);
    CHECK_THAT(a.prompt.en, Contains("n = ") && Contains("α = "));
    // The answer is the local model at the drawn values: K_r L_p cos^n α, θ = 30° < 90°.
    const Material m = a.state.scene.materials[0];
    const double cos_a = std::cos(double(a.question.alpha) * 3.14159265358979 / 180.0);
    CHECK(a.expected == Approx(0.5 * std::pow(cos_a, double(m.n))).margin(1e-4));
}

TEST_CASE("the highlight question: Phong's largest L_r, and the diffuse slip", "[lessons]") {
    const Lesson lesson = load_lesson(kLessons / "05_phong_specular.json");
    const QuestionInstance q = pose(lesson, 3);
    // The light (3, 3, 4) is up and to the right of the eye (0, 0, 4): the highlight lies
    // right of and above the sphere's centre (80, 60) on screen, halfway towards the light.
    CHECK(q.x > 80);
    CHECK(q.y < 60);
    REQUIRE_FALSE(q.slips.empty());
    const Slip& diffuse = q.slips[0];
    const Feedback f =
        grade(q, std::to_string(diffuse.x) + "," + std::to_string(diffuse.y), Language::English);
    CHECK_FALSE(f.correct);
    REQUIRE(f.slip);
    CHECK_THAT(f.slip->en, Contains("diffuse term is largest"));
}

TEST_CASE("the transparency lesson's K_t labelling question follows the formula", "[lessons]") {
    // glass: K_0 = 0.9, K_1 = 0.2, p = 2: K_t(β = 0) = K_0 = 0.9 weighs the background most,
    // so the head-on end (K_0) is the more transparent one, whatever the slide's labels say.
    const Lesson lesson = load_lesson(kLessons / "07_transparency.json");
    const QuestionInstance q = pose(lesson, 3);
    CHECK(answer_text(q) == "K_0");
    CHECK_THAT(pick(Language::English, q.reason), Contains("K_t(β = 0°) = 0.900"));
    const QuestionInstance K_t = pose(lesson, 1);
    CHECK(K_t.expected == Approx(0.9).margin(0.01));
}

}  // namespace
