// Lesson slides: one page per step plus each question's answer and a title; a slide's text
// is the step's narration and the derivation of its target (computed here again from the
// scene and the trace, not copied from the slides' code); two slides match their stored
// pictures; bad lessons and bad ranges get their located errors and leave no file behind.
#include <fstream>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>

#include "figure_test_files.h"
#include "png_compare.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/question.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/figures/figure.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/raster.h"

namespace fs = std::filesystem;
using namespace shadelab;
using namespace shadelab::figures;
using shadelab::test::has_text;

namespace {

const fs::path kSource = SHADELAB_SOURCE_DIR;
const fs::path kLessons = kSource / "lessons";
const fs::path kGouraud = kLessons / "lessons" / "10_gouraud_triangle.json";
const fs::path kFlat = kLessons / "lessons" / "08_flat_mach_bands.json";

fs::path out_dir() {
    const fs::path d = fs::path(SHADELAB_BINARY_DIR) / "test-output" / "lesson-slides";
    fs::create_directories(d);
    return d;
}

std::size_t pdf_pages(const fs::path& pdf) {
    const std::string s = test::read_file_text(pdf);
    const std::regex page("/Type /Page\\b(?!s)");
    return std::size_t(
        std::distance(std::sregex_iterator(s.begin(), s.end(), page), std::sregex_iterator()));
}

// A text as the SVG's layer holds it: the notation's sub- and superscripts set inline
// ("I_a" is drawn as I with a subscript a: "Ia"), XML-escaped, leading spaces dropped.
std::string as_drawn(const std::string& text) {
    std::string out;
    std::size_t i = text.find_first_not_of(' ');
    if (i == std::string::npos) return "";
    while (i < text.size()) {
        std::size_t j = text.find(' ', i);
        if (j == std::string::npos) j = text.size();
        std::string word = text.substr(i, j - i);
        if (word.find('_') != std::string::npos || word.find('^') != std::string::npos) {
            std::string w;
            for (char c : word)
                if (c != '_' && c != '^' && c != '{' && c != '}') w += c;
            for (std::size_t at = w.find('\''); at != std::string::npos; at = w.find('\''))
                w.replace(at, 1, "\u2032");
            word = w;
        }
        out += word;
        if (j < text.size()) out += ' ';
        i = j + 1;
    }
    std::string esc;
    for (char c : out) {
        if (c == '&')
            esc += "&amp;";
        else if (c == '<')
            esc += "&lt;";
        else if (c == '>')
            esc += "&gt;";
        else if (c == '"')
            esc += "&quot;";
        else
            esc += c;
    }
    return esc;
}

Request slides(const fs::path& lesson, Format f, const std::string& name) {
    Request r;
    r.kind = Kind::Lesson;
    r.lesson = lesson;
    r.format = f;
    r.language = Language::English;
    r.out = out_dir() / (name + (f == Format::Pdf ? ".pdf" : f == Format::Svg ? ".svg" : ".png"));
    return r;
}

std::string error_of(const Request& r) {
    try {
        make_figure(r, kLessons);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("lesson slides: a title page, a slide per step, and an answer slide per question") {
    // 10_gouraud_triangle.json: 6 steps, each asking a question → 1 + 6 + 6 = 13 pages.
    Request r = slides(kGouraud, Format::Pdf, "gouraud");
    make_figure(r, kLessons);
    CHECK(pdf_pages(r.out) == 13);
    // 08_flat_mach_bands.json: 4 steps, steps 3 and 4 ask → 1 + 4 + 2 = 7 pages.
    Request f = slides(kFlat, Format::Pdf, "flat");
    f.language = Language::JapaneseEnglish;
    make_figure(f, kLessons);
    CHECK(pdf_pages(f.out) == 7);
    // Every shipped lesson: the count from the lesson as loaded.
    for (const fs::path& file : course::list_lessons(kLessons / "lessons")) {
        const course::Lesson L = course::load_lesson(file);
        std::size_t questions = 0;
        for (const course::Step& s : L.steps) questions += s.question.has_value();
        Request each = slides(file, Format::Pdf, "each_" + file.stem().string());
        make_figure(each, kLessons);
        INFO(file.string());
        CHECK(pdf_pages(each.out) == 1 + L.steps.size() + questions);
    }
    // Steps 2 to 3 of the Gouraud lesson: the title, two questions and their answers; as
    // numbered PNG files.
    Request p = slides(kGouraud, Format::Png, "range");
    p.lesson_steps = std::array<int, 2>{2, 3};
    p.dpi = 20;
    const Written w = make_figure(p, kLessons);
    REQUIRE(w.files.size() == 5);
    CHECK(w.files[0].filename() == "range_001.png");
    CHECK(w.files[4].filename() == "range_005.png");
    for (const fs::path& file : w.files) CHECK(fs::exists(file));
    CHECK(parse_step_range("2-3") == std::array<int, 2>{2, 3});
    CHECK(parse_step_range("4") == std::array<int, 2>{4, 4});
}

TEST_CASE(
    "lesson slides: a question's slide holds the prompt, not the answer; the answer's slide "
    "holds the computed value and the derivation") {
    for (Language l : {Language::English, Language::Japanese}) {
        const bool ja = l == Language::Japanese;
        Request r = slides(kGouraud, Format::Svg, ja ? "gouraud_ja" : "gouraud_en");
        r.language = l;
        r.lesson_steps = std::array<int, 2>{1, 1};
        const Written w = make_figure(r, kLessons);
        REQUIRE(w.files.size() == 3);  // title, question, answer
        const std::vector<std::string> title = test::svg_texts(w.files[0]);
        const std::vector<std::string> question = test::svg_texts(w.files[1]);
        const std::vector<std::string> answer = test::svg_texts(w.files[2]);
        INFO(w.files[1].string());
        CHECK(has_text(title, ja ? "グーローシェーディング: 1 つの三角形の走査線補間"
                                 : "Gouraud shading: scanline interpolation on one triangle"));
        // Step 1: vertex 2 of the one triangle. By hand (tests/CMakeLists.txt): under Gouraud,
        // I(v2) = (0.941, 0.632, 0.322).
        CHECK(has_text(question, as_drawn(ja ? "グーローシェーディング（1971"
                                             : "Gouraud shading (1971) first evaluates")));
        CHECK(has_text(question, ja ? "頂点 v2 の I (r) は?" : "I (r) at vertex v2?"));
        CHECK_FALSE(has_text(question, "0.941"));
        CHECK(has_text(answer, "0.941"));
        // The derivation on the answer slide: the vertex's lines, derived here from a render
        // of the lesson's scene under Gouraud shading with the whole trace.
        const Scene scene = formats::load_scene(kLessons / "scenes" / "single_triangle.json");
        Trace trace;
        TraceRecorder rec(trace);
        Image image;
        RenderOptions o;
        o.shading = ShadingMode::Gouraud;
        render(scene, o, image, rec);
        const RecordRef v2 = find_step(trace, {StepName::Kind::MeshVertex, 0, 2, 0, 0, 0});
        DerivationOptions d;
        d.language = ja ? Language::Japanese : Language::English;
        const std::vector<std::string> lines = derive_vertex(trace, v2.index, d);
        REQUIRE(lines.size() >= 3);
        for (const std::string& line : lines) {
            INFO(line);
            CHECK(has_text(answer, as_drawn(line)));
            CHECK_FALSE(has_text(question, as_drawn(line)));
        }
        CHECK(has_text(answer, "I (r) = " + format_number(trace.vertices[v2.index].I.r, 4)));
    }
}

TEST_CASE(
    "lesson slides: a step's slide holds its narration and its derivation, as lesson show "
    "prints them, in English and Japanese") {
    // 08_flat_mach_bands.json step 1: triangle 78 of the coarse sphere, flat shaded, no
    // question: the slide shows the triangle's derivation (its face's lighting, its vertices).
    const course::Lesson L = course::load_lesson(kFlat);
    const course::Rendered rendered = course::render_state(course::state_at(L, 0));
    const RecordRef ref = find_step(rendered.trace, *L.steps[0].target);
    REQUIRE(ref.kind == RecordKind::Triangles);
    // And from the algorithms alone: the face's lighting record gives the flat I.
    const TriangleRecord& tri = rendered.trace.triangles[ref.index];
    REQUIRE(tri.lighting != kNone);
    for (Language l : {Language::English, Language::Japanese}) {
        const bool ja = l == Language::Japanese;
        Request r = slides(kFlat, Format::Svg, ja ? "flat_ja" : "flat_en");
        r.language = l;
        r.lesson_steps = std::array<int, 2>{1, 1};
        const Written w = make_figure(r, kLessons);
        REQUIRE(w.files.size() == 2);  // title, step
        const std::vector<std::string> t = test::svg_texts(w.files[1]);
        INFO(w.files[1].string());
        CHECK(has_text(t, as_drawn(ja ? L.steps[0].narration.ja : L.steps[0].narration.en)));
        const std::vector<std::string> lines =
            course::derivation_text(rendered, ref, ja ? Language::Japanese : Language::English);
        REQUIRE(lines.size() >= 3);
        for (const std::string& line : lines) {
            INFO(line);
            CHECK(has_text(t, as_drawn(line)));
        }
        CHECK(has_text(t, format_rgb(tri.I_flat)));
    }
}

TEST_CASE("lesson slides: two slides' PNGs match their stored references within tolerance") {
    // 30 dpi, English (300 × 169 pixels): the question of step 2 (the scanline, its vertices
    // named by mesh index) and the answer of step 5 (the pixel, I_p with its derivation).
    const bool update = test::updating_figure_references();
    const struct {
        int step;
        std::size_t page;  // in the files of that one step: 0 title, 1 question, 2 answer
        const char* name;
    } wants[] = {{2, 1, "lesson-10-question-2"}, {5, 2, "lesson-10-answer-5"}};
    for (const auto& want : wants) {
        Request r = slides(kGouraud, Format::Png, std::string("ref_") + want.name);
        r.dpi = 30;
        r.lesson_steps = std::array<int, 2>{want.step, want.step};
        const Written w = make_figure(r, kLessons);
        REQUIRE(w.files.size() == 3);
        const fs::path ref =
            kSource / "tests" / "figures" / "data" / (std::string(want.name) + ".png");
        if (update) {
            fs::copy_file(w.files[want.page], ref, fs::copy_options::overwrite_existing);
            continue;
        }
        test::check_png_matches(w.files[want.page], ref);
    }
}

TEST_CASE("lesson slides: a bad lesson or a bad range gets its located error, no file is left") {
    const fs::path keep = test::make_kept_file(out_dir(), "slides");
    Request r = slides(kGouraud, Format::Pdf, "kept");
    r.out = keep;

    r.lesson_steps = std::array<int, 2>{3, 99};
    CHECK_THAT(error_of(r), Catch::Contains("--steps: steps 3-99 do not exist") &&
                                Catch::Contains("has steps 1 to 6"));
    r.lesson_steps = std::array<int, 2>{5, 2};
    CHECK_THAT(error_of(r), Catch::Contains("steps 5-2 run backwards"));
    r.lesson_steps = std::array<int, 2>{0, 2};
    CHECK_THAT(error_of(r), Catch::Contains("steps 0-2 do not exist"));
    r.lesson_steps.reset();
    CHECK_THROWS_WITH(parse_step_range("two"),
                      Catch::Contains("'two': expected a step or a range"));
    CHECK_THROWS_WITH(parse_step_range("2-"), Catch::Contains("'2-': expected"));

    // A lesson that points at a triangle the scene lacks: the lessons module's error, with
    // the file and the JSON pointer.
    std::string text = test::read_file_text(kGouraud);
    const std::string scene = "\"../scenes/single_triangle.json\"";
    text.replace(text.find(scene), scene.size(),
                 "\"" + (kLessons / "scenes" / "single_triangle.json").string() + "\"");
    const std::string triangle = "\"triangle\": 0";
    text.replace(text.find(triangle), triangle.size(), "\"triangle\": 40");
    const fs::path bad = out_dir() / "bad_lesson.json";
    std::ofstream(bad) << text;
    r.lesson = bad;
    CHECK_THAT(error_of(r),
               Catch::Contains("bad_lesson.json: /steps/1/triangle") && Catch::Contains("40"));
    r.lesson = out_dir() / "no_such_lesson.json";
    CHECK_THAT(error_of(r), Catch::Contains("no_such_lesson.json"));
    r.lesson = kGouraud;
    r.size = Size::Column;
    CHECK_THAT(error_of(r), Catch::Contains("lesson slides are drawn as slide (16:9) or a4"));
    r.size = Size::Slide;
    r.out = out_dir() / "slides.gif";
    CHECK_THAT(error_of(r), Catch::Contains("not as a GIF"));

    test::check_kept_file_untouched(keep);
}

TEST_CASE("lesson slides: from a figure spec, with the lesson, its steps and the a4 page") {
    const fs::path dir = out_dir();
    const std::string lesson = kGouraud.string();
    const auto ok = load_spec(
        test::write_text_file(dir / "lesson_spec.json",
                              R"({"kind": "lesson", "lesson": ")" + lesson + R"(", "steps": "2-3",
        "size": "a4", "language": "ja", "out": "handout.pdf"})"));
    REQUIRE(ok.size() == 1);
    CHECK(ok[0].kind == Kind::Lesson);
    CHECK(ok[0].lesson == kGouraud);
    CHECK(ok[0].lesson_steps == std::array<int, 2>{2, 3});
    CHECK(ok[0].size == Size::A4);
    make_figure(ok[0], kLessons);
    CHECK(pdf_pages(dir / "handout.pdf") == 5);  // the title, two questions, two answers

    auto error_of_spec = [&](const std::string& name, const std::string& text) -> std::string {
        try {
            load_spec(test::write_text_file(dir / name, text));
        } catch (const InputError& e) {
            return e.what();
        }
        return "(no error)";
    };
    CHECK_THAT(error_of_spec("no_lesson.json", R"({"kind": "lesson", "out": "a.pdf"})"),
               Catch::Contains("no_lesson.json: /lesson: missing key, expected the lesson file"));
    CHECK_THAT(error_of_spec("bad_steps.json", R"({"kind": "lesson", "lesson": "x.json",
        "steps": "two", "out": "a.pdf"})"),
               Catch::Contains("bad_steps.json: /steps: expected a step or a range"));
}
