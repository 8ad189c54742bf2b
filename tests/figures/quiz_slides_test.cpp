// A quiz that hides what it asks, on the slides: for every question of every shipped lesson,
// the question's slide holds none of the answer's telltales (concealment.h: the number at 3
// and 4 decimals, the pixel "x, y", a choice's telling form), and the answer's slide holds
// the number or the pixel. The slides of a lesson are one SVG each: the title, then one per
// step, two (the question's, the answer's) for a step with a question.
#include <catch2/catch.hpp>

#include "figure_test_files.h"
#include "shadelab/course/concealment.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
#include "shadelab/figures/figure.h"

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::figures;

namespace {
const fs::path kLessons = fs::path(SHADELAB_SOURCE_DIR) / "lessons";

std::string joined(const std::vector<std::string>& texts) {
    std::string out;
    for (const std::string& t : texts) out += t + "\n";
    return out;
}
}  // namespace

TEST_CASE("quiz slides: no question's slide shows its answer, the answer's slide does",
          "[figures][lessons][quiz]") {
    const fs::path dir = fs::path(SHADELAB_BINARY_DIR) / "test-output" / "quiz-slides";
    fs::create_directories(dir);
    std::size_t questions = 0;
    for (const fs::path& file : course::list_lessons(kLessons / "lessons")) {
        const course::Lesson lesson = course::load_lesson(file, false);
        Request r;
        r.kind = Kind::Lesson;
        r.lesson = file;
        r.format = Format::Svg;
        r.language = Language::Japanese;
        r.out = dir / (file.stem().string() + ".svg");
        const Written w = make_figure(r, kLessons);
        std::size_t at = 1;  // after the title
        for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
            if (!lesson.steps[k].question) {
                ++at;
                continue;
            }
            REQUIRE(at + 1 < w.files.size());
            ++questions;
            const course::QuestionInstance q = course::pose(lesson, k, 0);
            const course::Concealment c = course::concealment_of(q);
            const std::string question = joined(test::svg_texts(w.files[at]));
            const std::string answer = joined(test::svg_texts(w.files[at + 1]));
            INFO(file.filename().string() << " step " << k + 1 << ": " << question);
            CHECK(course::telltale_in(question, c).value_or("").empty());
            // (A whole number below 10 or a zero has no telltale: nothing to find.)
            if (q.question.kind != course::QuestionKind::Choice && !c.telltales.empty())
                CHECK(course::telltale_in(answer, c).has_value());
            at += 2;
        }
        CHECK(at == w.files.size());
    }
    CHECK(questions >= 40);
}
