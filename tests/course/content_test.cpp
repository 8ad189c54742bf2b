// The lessons' content against their own answers: what a step says, shows and works out
// matches the question it asks (the light it names, the value its narration calls "≈", the
// triangle its working shows, what L_b is at a glass pixel), and a slip is named only when the
// answer tells it apart.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include "check.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace {

using Catch::Matchers::Contains;
using namespace shadelab;
using namespace shadelab::course;

const std::filesystem::path kLessons =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons";

std::string joined(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

// The symbol a number question's narration would use for what it asks.
std::string symbol_of(Quantity q) {
    switch (q) {
        case Quantity::cos_theta:
            return "cos θ";
        case Quantity::cos_alpha:
            return "cos α";
        case Quantity::cos_n_alpha:
            return "cos^n α";
        case Quantity::L_d:
            return "L_d";
        case Quantity::L_r:
            return "L_r";
        case Quantity::L_c:
            return "L_c";
        case Quantity::K_t:
            return "K_t";
        case Quantity::L_t:
            return "L_t";
        case Quantity::I_p:
            return "I_p";
        default:
            return "";
    }
}

}  // namespace

TEST_CASE("a question names the light as its working numbers it", "[lessons][content]") {
    // The working numbers the lights from 1 ("light 1: L = …"); a prompt naming "light 0" or
    // "光源 0" asks about a light the working never shows.
    const std::regex named(R"((light|光源) (\d+))");
    for (const std::filesystem::path& file : list_lessons(kLessons)) {
        const Lesson lesson = load_lesson(file);
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            const Step& s = lesson.steps[k];
            if (!s.question || !s.target) continue;
            for (const std::string& prompt : {s.question->prompt.en, s.question->prompt.ja}) {
                std::smatch m;
                if (!std::regex_search(prompt, m, named)) continue;
                INFO(file.filename().string() << " step " << k + 1 << ": " << prompt);
                const QuestionInstance q = pose(lesson, k);
                const std::string working =
                    joined(derivation_text(q.rendered, *q.record, Language::English));
                CHECK_THAT(working, Contains("light " + m[2].str() + ": L = "));
            }
        }
    }
}

TEST_CASE("a value a narration calls \"≈\" for what its question asks is accepted",
          "[lessons][content]") {
    // Lesson 04's terminator step said "cos θ ≈ 0" while its answer is 0.0074 (± 0.005): a
    // student who took the narration at its word was marked wrong.
    for (const std::filesystem::path& file : list_lessons(kLessons)) {
        const Lesson lesson = load_lesson(file);
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            const Step& s = lesson.steps[k];
            if (!s.question || s.question->kind != QuestionKind::Number) continue;
            const std::string sym = symbol_of(s.question->quantity);
            if (sym.empty()) continue;
            const std::regex said(std::regex_replace(sym, std::regex(R"([\^])"), R"(\^)") +
                                  R"( ≈ (−?-?[0-9]+(\.[0-9]+)?))");
            for (const std::string& text : {s.narration.en, s.narration.ja}) {
                std::smatch m;
                if (!std::regex_search(text, m, said)) continue;
                INFO(file.filename().string() << " step " << k + 1 << " says " << m[0].str());
                const QuestionInstance q = pose(lesson, k);
                CHECK(grade(q, m[1].str(), Language::English).correct);
            }
        }
    }
}

TEST_CASE("degrees taken as radians is not named for an answer of 0", "[lessons][content]") {
    // cos(60 rad) < 0: the radian-mode calculator gives L = 0, as does a blank guess; 0 says
    // nothing about the unit. Lesson 03 step 5 (θ = 60°, α = 30°) and lesson 05 step 5.
    for (const auto& [name, step] :
         {std::pair{"03_local_model.json", 4u}, std::pair{"05_phong_specular.json", 4u}}) {
        INFO(name);
        const Lesson lesson = load_lesson(kLessons / name);
        const QuestionInstance q = pose(lesson, step);
        const Feedback f = grade(q, "0", Language::English);
        CHECK_FALSE(f.correct);
        CHECK_FALSE(f.slip.has_value());
        CHECK_THAT(joined(f.lines), !Contains("radians"));
    }
    // A radian slip that gives a non-zero value is still recognised (lesson 04's last step:
    // θ = 43° there, 0.8 · cos(43 rad) = 0.8 · 0.5551 = 0.4441).
    const Lesson lambert = load_lesson(kLessons / "04_lambert.json");
    const QuestionInstance q = pose(lambert, 3);
    REQUIRE(q.question.theta == 43.0f);
    const Feedback f = grade(q, "0.444", Language::English);
    REQUIRE(f.slip.has_value());
    CHECK(f.slip->en == "degrees taken as radians");
}

TEST_CASE("a practice step works out the triangle its question draws", "[lessons][content]") {
    // Lesson 10 step 6 draws a new triangle; the step shows that triangle's working (attempt
    // 0: corners (−0.25, 0.45, 0), (−0.95, −0.55, 0), (1.15, 0, 0)), not the scene's.
    const Lesson lesson = load_lesson(kLessons / "10_gouraud_triangle.json");
    for (std::uint64_t attempt : {0u, 2u}) {
        const ShownStep shown = shown_step(lesson, 5, attempt);
        REQUIRE(shown.question);
        const QuestionInstance& q = *shown.question;
        const std::string working =
            joined(derivation_text(shown.rendered, *q.record, Language::English));
        const Object& o = shown.state.scene.objects[0];
        char corner[64];
        std::snprintf(corner, sizeof corner, "P = (%.3f, %.3f",
                      double(o.mesh.positions[o.mesh.triangles[0][0]].x),
                      double(o.mesh.positions[o.mesh.triangles[0][0]].y));
        std::string c = corner;
        c = std::regex_replace(c, std::regex("-"), "−");
        CHECK_THAT(working, Contains(c));
        char value[32];
        std::snprintf(value, sizeof value, " = (%.3f, ", q.expected);
        CHECK_THAT(working, Contains(value));
    }
    const ShownStep first = shown_step(lesson, 5, 0);
    CHECK_THAT(first.question->prompt.en, Contains("(−0.25, 0.45, 0.00)"));
    const glm::vec3 p = first.state.scene.objects[0].mesh.positions[0];
    const glm::vec3 scene_p = lesson.scene.objects[0].mesh.positions[0];
    CHECK(p != scene_p);
}

TEST_CASE("a glass pixel's working: L_p' of the surface, L_b seen through the back face",
          "[lessons][content]") {
    const Lesson lesson = load_lesson(kLessons / "07_transparency.json");
    const QuestionInstance q = pose(lesson, 2);  // L_t at pixel (80, 60)
    const std::string en = joined(derivation_text(q.rendered, *q.record, Language::English));
    const std::string ja = joined(derivation_text(q.rendered, *q.record, Language::Japanese));
    // Never "L_t = 0.000 (opaque …)" on glass: the lighting gives the glass's own light.
    CHECK_THAT(en, !Contains("opaque"));
    CHECK_THAT(ja, !Contains("不透明"));
    CHECK_THAT(en, Contains("L_p' = L_d + L_r + L_c = "));
    // The front face's L_b is the back face's composite over the wall, not the wall itself:
    // the back face composites the wall's 0.749 to 0.674 (its K_t 0.9: 0.9 · 0.749 + 0.1 ·
    // L_p' of the inside), which the front face then takes as L_b.
    const Trace& t = q.rendered.trace;
    const CompositeRecord* front = nullptr;
    for (const CompositeRecord& c : t.composites)
        if (c.pixel == q.record->index) front = &c;
    REQUIRE(front);
    const CompositeRecord* back = nullptr;
    for (const CompositeRecord& c : t.composites)
        if (&c != front && std::fabs(c.L_t.r - front->L_b.r) < 1e-6f &&
            std::fabs(c.L_t.g - front->L_b.g) < 1e-6f)
            back = &c;
    REQUIRE(back);
    CHECK(front->L_b.r == Approx(0.674).margin(0.0005));
    CHECK(back->L_b.r == Approx(0.749).margin(0.0005));
    // …and the narration says so, in both languages.
    const Step& s = lesson.steps[2];
    CHECK_THAT(s.narration.en, Contains("back face"));
    CHECK_THAT(s.narration.ja, Contains("裏側"));
}

TEST_CASE("Gouraud meets Phong on one pixel: N_a, N_b, N_p and both I_p, worked by hand",
          "[lessons][content][hand]") {
    // The triangle v0 (−1, −0.7, 0), v1 (1, −0.7, 0), v2 (0, 0.8, 0) seen through the
    // orthographic camera (24 pixels a unit): screen v0 (8, 40.8), v1 (56, 40.8), v2 (32, 4.8).
    // Unit normals: N(v2) = (0, 0.55, 1)/1.14127 = (0, 0.48192, 0.87622),
    // N(v0) = (−0.45, −0.3, 1)/1.13688 = (−0.39582, −0.26388, 0.87960), N(v1) its mirror.
    const Lesson lesson = load_lesson(kLessons / "15_gouraud_meets_phong.json");
    // Vertex v2 under Gouraud: the point light at (0, 0, 6); L = (0, −0.8, 6)/6.0531,
    // N·L = 0.80485, R·V = 2 · 0.80485 · 0.87622 − 0.99123 = 0.41922, 0.41922^20 ≈ 3e-8: no
    // specular. I(b) = 1.1 · 0.5 · 0.80485 = 0.44267.
    CHECK(pose(lesson, 2).expected == Approx(0.44267).margin(0.0005));
    // Scanline y_p = 20.5 under Phong: vertex 1 = v2, weights (20.5 − 40.8)/(4.8 − 40.8) =
    // 0.56389 and 0.43611. N_a = (−0.17262, 0.15667, 0.87769); N_b = (0.17262, …).
    CHECK(pose(lesson, 3).expected == Approx(0.15667).margin(0.0005));
    CHECK(pose(lesson, 4).expected == Approx(0.17262).margin(0.0005));
    // Pixel (32, 20): x_a = 21.533, x_b = 42.467, (x_b − x_p)/(x_b − x_a) = 0.47611;
    // N_p = (0.00825, 0.15667, 0.87769), |N_p| = 0.89160, N_p / |N_p| = (0.00925, 0.17572,
    // 0.98440).
    const QuestionInstance n_p = pose(lesson, 5);
    CHECK(n_p.expected == Approx(0.98440).margin(0.0005));
    // Forgetting the normalisation is recognised: 0.878 is N_p's z before it.
    const Feedback raw = grade(n_p, "0.878", Language::English);
    REQUIRE(raw.slip.has_value());
    CHECK(raw.slip->en == "N_p not normalised");
    // Pixel (32, 25), y_p = 25.5, the vertex weight 0.425. Phong: N_p / |N_p| = (0.00937,
    // 0.06034, 0.99813) at P = (0.0208, −0.0625, 0); cos θ = 0.99867, cos α = 0.99367,
    // L_d = 0.5 · 0.99867 = 0.49933, L_r = 0.4 · 0.99367^20 = 0.35231, L_c = 0.08516:
    // I_p(b) = 0.93681. Gouraud: I(v0) b = 1.1 · 0.5 · 0.76712 = 0.42192 (N·L = 0.76712,
    // no specular), I_a = I_b = 0.44267 · 0.425 + 0.42192 · 0.575 = 0.43073 = I_p(b).
    CHECK(pose(lesson, 6).expected == Approx(0.93681).margin(0.0005));
    CHECK(pose(lesson, 7).expected == Approx(0.43073).margin(0.0005));
    // The light moved along x: Phong's highlight moves smoothly to the right, a few pixels a
    // step; Gouraud's brightest pixel sits at vertex v1 (56, 40.8) once the highlight reaches
    // it.
    const QuestionInstance first = pose(lesson, 9), third = pose(lesson, 11);
    CHECK(first.x == 31);
    CHECK(third.x > first.x + 8);
    const QuestionInstance jump = pose(lesson, 12);
    CHECK(jump.x == 55);
    CHECK(jump.y == 40);
    // Every conceptual question explains each of its options.
    for (std::size_t k = 0; k < lesson.steps.size(); ++k)
        if (lesson.steps[k].question && lesson.steps[k].question->quantity == Quantity::conceptual)
            for (const ConceptOption& o : lesson.steps[k].question->options)
                CHECK_FALSE(o.why.ja.empty());
}

TEST_CASE("a conceptual question: its options, the right one, and why each is or is not",
          "[lessons][content]") {
    const Lesson lesson = load_lesson(kLessons / "15_gouraud_meets_phong.json");
    const QuestionInstance q = pose(lesson, 1);  // under Gouraud, what becomes of the highlight?
    REQUIRE(q.choices.size() == 3);
    CHECK(answer_text(q) == "b");
    CHECK(grade(q, "b", Language::English).correct);
    const Feedback wrong = grade(q, "a", Language::Japanese);
    CHECK_FALSE(wrong.correct);
    const std::string said = joined(wrong.lines);
    CHECK_THAT(said, Contains("a: ハイライトは頂点の間にある"));      // why "a" is not it
    CHECK_THAT(said, Contains("理由: どの頂点でも cos α は小さく"));  // why "b" is
    // A lesson that marks no option right, or two, is refused at load time.
    const std::string bad =
        R"({"shadelab_lesson": 1, "title": {"ja": "t", "en": "t"},
            "scene": "../scenes/highlight_triangle.json",
            "steps": [{"narration": {"ja": "n", "en": "n"}, "question": {"kind": "choice",
              "quantity": "concept", "prompt": {"ja": "p", "en": "p"}, "options": [
              {"id": "a", "label": {"ja": "a", "en": "a"}, "why": {"ja": "w", "en": "w"}},
              {"id": "b", "label": {"ja": "b", "en": "b"}, "why": {"ja": "w", "en": "w"}}]}}]})";
    CHECK_THROWS_WITH(parse_lesson(bad, "x.json", kLessons, false),
                      Contains("x.json: /steps/0/question/options: exactly one option is right"));
}
