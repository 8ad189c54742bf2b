// Two players side by side without a window (side_by_side.h): the lecture's one-triangle
// scene rendered with the reference's step functions and with a typical wrong answer plugged
// into the real rasterizer (StepFunctions), the first difference where the grader places it,
// the differing pixels recomputed independently, both sides on the same step while stepping,
// and the reference against itself showing nothing; in ImGui's frames without a window
// (support/headless.h), the window's side by side as `shadelab app A --compare B` opens it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/support/headless.h"
#include "app/support/scratch.h"
#include "shadelab/app/app.h"
#include "shadelab/app/side_by_side.h"
#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {

const std::filesystem::path kTriangle =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/scenes/single_triangle.json";

// Typical wrong answers (as the grading suites list them): I_a with the weights swapped, and
// x_a with them swapped (which moves the crossings, so the spans change length).
glm::vec3 mirrored_I(glm::vec3 I_1, glm::vec3 I_2, EdgeWeights w) {
    return I_1 * w.w_2 + I_2 * w.w_1;
}
float mirrored_x(float x_1, float x_2, EdgeWeights w) {
    return x_1 * w.w_2 + x_2 * w.w_1;
}

RenderOptions gouraud(const StepFunctions* steps = nullptr, int width = 0, int height = 0) {
    RenderOptions o;
    o.shading = ShadingMode::Gouraud;
    o.steps = steps;
    o.width = width;
    o.height = height;
    return o;
}

// The scene rendered (traced) with `steps` and opened as a trace.
std::shared_ptr<Player> traced(const RenderOptions& o, const std::string& label) {
    const Scene scene = formats::load_scene(kTriangle);
    Trace trace;
    Image image;
    TraceRecorder recorder(trace);
    render(scene, o, image, recorder);
    auto p = std::make_shared<Player>();
    p->open_trace(std::move(trace), label);
    return p;
}

StepFunctions with(void (*change)(StepFunctions&)) {
    StepFunctions t = reference_steps();
    change(t);
    return t;
}

const StepFunctions kMirroredI = with([](StepFunctions& t) { t.edge_I = mirrored_I; });
const StepFunctions kMirroredX = with([](StepFunctions& t) { t.edge_x = mirrored_x; });

std::string name(const Player& p) {
    return to_string(p.current_name());
}

}  // namespace

TEST_CASE("A mirrored I_a: the first difference is the first scanline, and both sides go there",
          "[app][side_by_side]") {
    // As tests/exercises places it: v2 at screen y = 18 − 18 · 0.8 = 3.6 is the top vertex;
    // the first pixel centre below it is y_p = 4.5, row 4, of mesh triangle 0. There 1 = v2,
    // 2 = v1 (y 25.2): w_1 = (4.5 − 25.2)/(3.6 − 25.2) = 0.95833, so
    // I_a = 0.941 · 0.95833 + 0.554 · 0.04167 = 0.925 (red) and the mirror gives
    // 0.941 · 0.04167 + 0.554 · 0.95833 = 0.570.
    SideBySide pair;
    pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredI), "mirror"),
              PairRole::Graded);
    REQUIRE(pair.active());
    const std::optional<TraceDifference>& d = pair.first_difference();
    REQUIRE(d);
    CHECK(d->stage == CompareStage::Scanlines);
    REQUIRE(d->step);
    CHECK(to_string(*d->step) == "scanline y = 4 of triangle 0 of object 0");
    CHECK(d->y_p == 4.5f);
    CHECK(d->half == 0);
    REQUIRE_FALSE(d->fields.empty());
    // The weights and the crossings x_a, x_b agree: I_a is the first field that differs.
    CHECK(d->fields.front().field == "I_a");
    CHECK(d->fields.front().want.rfind("(0.925", 0) == 0);
    CHECK(d->fields.front().got.rfind("(0.569", 0) == 0);

    REQUIRE(pair.go_to_first_difference());
    CHECK(pair.reference().current().kind == Grain::Scanline);
    CHECK(name(pair.reference()) == "scanline y = 4 of triangle 0 of object 0");
    CHECK(name(pair.student()) == "scanline y = 4 of triangle 0 of object 0");
    CHECK(pair.last_follow() == Follow::Same);

    // The formula panel there: the lines carrying I_a's numbers are marked on both sides,
    // the crossing x_a's are not.
    const ComparedFormulas f =
        compare_formula_text(pair.reference(), pair.student(), Language::English);
    CHECK(f.heading == "scanline y = 4 of triangle 0 of object 0");
    const auto marked = [](const std::vector<ComparedLine>& lines, const std::string& text) {
        return std::any_of(lines.begin(), lines.end(), [&](const ComparedLine& l) {
            return l.differs && l.text.find(text) != std::string::npos;
        });
    };
    CHECK(marked(f.reference, "(0.925, 0.621, 0.317)"));
    CHECK(marked(f.student, "(0.570, 0.380"));
    for (const std::vector<ComparedLine>* side : {&f.reference, &f.student}) {
        bool after_x_a = false;
        for (const ComparedLine& l : *side) {
            if (l.text.find("x_a = x_1") != std::string::npos) after_x_a = true;
            if (after_x_a && l.text.find("I_a = I_1") != std::string::npos) break;
            if (after_x_a) CHECK_FALSE(l.differs);  // x_a, x_b and their numbers agree
        }
        CHECK(after_x_a);
    }
    CHECK(difference_summary(pair, Language::English)
              .find("first difference: scanline y = 4 of triangle 0 of object 0 (scanlines): "
                    "I_a expected (0.925") != std::string::npos);
}

TEST_CASE("One count of differing pixels: the window's mask is the grader's",
          "[app][side_by_side]") {
    SideBySide pair;
    pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredI), "mirror"));
    // Recomputed without the players: both images rendered untraced, their linear colours
    // compared as every comparison does (values_agree).
    const Scene scene = formats::load_scene(kTriangle);
    Image want, got;
    render(scene, gouraud(), want);
    render(scene, gouraud(&kMirroredI), got);
    REQUIRE(want.color.size() == got.color.size());
    REQUIRE(pair.mask().size() == want.color.size());
    std::size_t count = 0;
    for (std::size_t i = 0; i < pair.mask().size(); ++i) {
        const bool differs = !values_agree(want.color[i], got.color[i]);
        count += differs;
        INFO("pixel " << i % 48 << ", " << i / 48);
        CHECK(pair.mask()[i] == std::uint8_t(differs));
    }
    CHECK(pair.differing_pixel_count() == count);
    // The grader's side-by-side image (its "N differing pixels in magenta") counts the same.
    std::size_t graded = 0;
    side_by_side(want, got, &graded);
    CHECK(graded == count);
    // The rule is the values', not their bytes': a colour that moves in its last bits is no
    // difference, one that moves beyond the tolerance is one, whatever bytes they round to.
    const std::vector<glm::vec3> a{glm::vec3(0.5f / 255.0f), glm::vec3(0.2f)};
    const std::vector<glm::vec3> b{glm::vec3(std::nextafter(0.5f / 255.0f, 1.0f)),
                                   glm::vec3(0.2001f)};
    CHECK(differing_pixels(a, b) == std::vector<std::uint8_t>{0, 1});
    // The mirror turns the triangle's shading around: most of its pixels change, the
    // background none (the corner (0, 0) is outside the triangle).
    CHECK(count > 100);
    CHECK_FALSE(pair.differs_at(0, 0));
    CHECK_FALSE(pair.differs_at(-1, 5));
    CHECK_FALSE(pair.differs_at(48, 5));
}

TEST_CASE("Each side's derivation holds of its own numbers", "[app][side_by_side]") {
    // The mirrored I_a at its first difference (scanline y = 4, w_1 = 0.9583, w_2 = 0.0417,
    // I_1 = (0.941, …), I_2 = (0.554, …)): the reference's line ends in its own I_a; the
    // student's substitutes the same recorded weights and gives what they give, 0.925, then
    // its own recorded I_a, 0.570, marked as not the formula's (no false "=").
    SideBySide pair;
    pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredI), "mirror"),
              PairRole::Graded);
    REQUIRE(pair.go_to_first_difference());
    const ComparedFormulas f =
        compare_formula_text(pair.reference(), pair.student(), Language::English);
    const auto line = [](const std::vector<ComparedLine>& lines, const std::string& part) {
        for (const ComparedLine& l : lines)
            if (l.text.find(part) != std::string::npos) return l;
        return ComparedLine{};
    };
    const ComparedLine want = line(f.reference, ") · 0.9583 + (");  // I_a's, not x_a's
    const ComparedLine got = line(f.student, ") · 0.9583 + (");
    INFO(want.text << "\n" << got.text);
    CHECK(want.text.ends_with("· 0.0417 = (0.925, 0.621, 0.317)"));
    CHECK(got.text.find("· 0.0417 = (0.925, 0.621, 0.317) ≠ (0.570, 0.380") != std::string::npos);
    CHECK(
        got.text.ends_with("(this trace's I_a: the function that computed it does not follow "
                           "this formula)"));
    CHECK(want.differs);
    CHECK(got.differs);
    // x_a, computed by the reference's edge_x on both sides, holds as before, no mark.
    CHECK(line(f.student, "x_a = x_1").text.find("≠") == std::string::npos);

    // Weights of the student's own (edge_weights swapped): shown as recorded, the y-fractions
    // that would not equal them left out, the formula's weights said beside.
    const StepFunctions swapped = with([](StepFunctions& t) {
        t.edge_weights = [](float y_1, float y_2, float y_p) {
            return EdgeWeights{(y_1 - y_p) / (y_1 - y_2), (y_p - y_2) / (y_1 - y_2)};
        };
    });
    const std::shared_ptr<Player> own = traced(gouraud(&swapped), "swapped weights");
    StepName row;
    row.kind = StepName::Kind::Scanline;
    row.y = 4;
    own->seek_to(row);
    const std::vector<std::string> text = to_text(own->formula_lines(DerivationOptions{}));
    std::string all;
    for (const std::string& l : text) all += l + "\n";
    INFO(all);
    CHECK(all.find("· 0.0417 + ") != std::string::npos);  // the recorded w_1 = 0.0417
    CHECK(all.find("the weights as this trace records them; the formula's are 0.9583, 0.0417") !=
          std::string::npos);
    CHECK(all.find("(4.5 − ") == std::string::npos);  // no fraction claimed equal to them
}

TEST_CASE("Two traces compared, not graded: neutral words, and the tint when asked for",
          "[app][side_by_side]") {
    // A flat render beside a Gouraud one: neither is the answer.
    RenderOptions flat = gouraud();
    flat.shading = ShadingMode::Flat;
    SideBySide compared;
    compared.open(traced(flat, "flat"), traced(gouraud(), "gouraud"));
    CHECK(compared.role() == PairRole::Compared);
    const std::string words = difference_summary(compared, Language::English);
    INFO(words);
    CHECK(words.find(" left ") != std::string::npos);
    CHECK(words.find(", right ") != std::string::npos);
    CHECK(words.find("expected") == std::string::npos);
    CHECK(words.find("got") == std::string::npos);
    const std::string ja = difference_summary(compared, Language::Japanese);
    CHECK(ja.find("期待値") == std::string::npos);
    CHECK(ja.find("左 ") != std::string::npos);
    // Graded, the same pair says expected / got.
    SideBySide graded;
    graded.open(traced(flat, "flat"), traced(gouraud(), "gouraud"), PairRole::Graded);
    CHECK(difference_summary(graded, Language::English).find(" expected ") != std::string::npos);
    CHECK(difference_summary(graded, Language::English).find(", got ") != std::string::npos);

    // The window: compared, the tint starts off (the checkbox turns it on); graded, on.
    const std::filesystem::path dir = testing::scratch_dir() / "shadelab_side_by_side_roles";
    std::filesystem::create_directories(dir);
    const auto write = [&](const RenderOptions& o, const std::string& file) {
        const Scene scene = formats::load_scene(kTriangle);
        Trace trace;
        Image image;
        TraceRecorder recorder(trace);
        render(scene, o, image, recorder);
        formats::write_trace(dir / file, trace);
        return (dir / file).string();
    };
    const std::string a = write(flat, "flat.sltrace"), b = write(gouraud(), "gouraud.sltrace");
    AppState s;
    REQUIRE(open_side_by_side(s, a, b));
    CHECK_FALSE(s.player.mark_differences);
    AppState t;
    REQUIRE(open_side_by_side(t, a, b, "reference", "yours", PairRole::Graded));
    CHECK(t.player.mark_differences);
    std::filesystem::remove_all(dir);
}

TEST_CASE("Stepping keeps both sides on the same step, by name, even where spans differ",
          "[app][side_by_side]") {
    SECTION("a mirrored I_a: the same spans, every step the same") {
        SideBySide pair;
        pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredI), "mirror"));
        pair.seek(0);
        int steps = 0;
        while (pair.step(Grain::Pixel, +1)) {
            ++steps;
            REQUIRE(pair.last_follow() == Follow::Same);
            REQUIRE(name(pair.student()) == name(pair.reference()));
            REQUIRE(pair.student().step_index() == pair.reference().step_index());
        }
        // From step 0 (the object) to each pixel record in turn.
        CHECK(steps == int(pair.reference().grain_count(Grain::Pixel)));
    }
    SECTION("a mirrored x_a: the spans move; a pixel not in the student's span shows its row") {
        SideBySide pair;
        pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredX), "mirror x"));
        // Every scanline is there on both sides (the rows follow from y alone).
        pair.seek(0);
        while (pair.step(Grain::Scanline, +1)) {
            REQUIRE(pair.last_follow() == Follow::Same);
            REQUIRE(name(pair.student()) == name(pair.reference()));
        }
        pair.seek(0);
        int same = 0, parent = 0, numbers_part = 0;
        while (pair.step(Grain::Pixel, +1)) {
            const StepName r = pair.reference().current_name(), s = pair.student().current_name();
            if (pair.student().step_index() != pair.reference().step_index()) ++numbers_part;
            if (pair.last_follow() == Follow::Same) {
                ++same;
                REQUIRE(to_string(s) == to_string(r));
            } else {
                REQUIRE(pair.last_follow() == Follow::Parent);
                ++parent;
                // The student's side shows the scanline that holds that pixel's row.
                REQUIRE(pair.student().current().kind == Grain::Scanline);
                REQUIRE(s.y == r.y);
                REQUIRE(s.triangle == r.triangle);
            }
        }
        CHECK(same > 0);
        CHECK(parent > 0);        // some reference pixels are outside the moved spans
        CHECK(numbers_part > 0);  // and the step numbers part: following is by name
    }
}

TEST_CASE("The reference against itself shows no difference", "[app][side_by_side]") {
    SideBySide pair;
    const StepFunctions table = reference_steps();  // the plain path, the same bytes
    pair.open(traced(gouraud(), "reference"), traced(gouraud(&table), "reference again"));
    CHECK_FALSE(pair.first_difference());
    CHECK(pair.differing_pixel_count() == 0);
    CHECK(std::count(pair.mask().begin(), pair.mask().end(), 1) == 0);
    CHECK_FALSE(pair.go_to_first_difference());
    pair.seek(0);
    while (pair.step(Grain::Pixel, +1)) {
        REQUIRE(pair.last_follow() == Follow::Same);
        const ComparedFormulas f =
            compare_formula_text(pair.reference(), pair.student(), Language::English);
        for (const ComparedLine& l : f.reference) REQUIRE_FALSE(l.differs);
        for (const ComparedLine& l : f.student) REQUIRE_FALSE(l.differs);
        if (pair.reference().step_index() > 400) break;  // the first rows suffice here
    }
    CHECK(difference_summary(pair, Language::English)
              .find("no difference: the traces agree record by record") != std::string::npos);
    CHECK(
        difference_summary(pair, Language::English).find("pixels whose colour differs: 0 / 1728") !=
        std::string::npos);  // 48 × 36
}

TEST_CASE("Traces of different sizes are refused naming both sizes; the pair keeps what it had",
          "[app][side_by_side]") {
    SideBySide pair;
    pair.open(traced(gouraud(), "reference"), traced(gouraud(&kMirroredI), "mirror"));
    const auto big = traced(gouraud(nullptr, 96, 72), "big.sltrace");
    REQUIRE_THROWS_WITH(pair.open(traced(gouraud(), "reference"), big),
                        Catch::Contains("big.sltrace") &&
                            Catch::Contains("is 96×72 pixels but reference is 48×36") &&
                            Catch::Contains("cannot be compared pixel by pixel"));
    CHECK(pair.active());
    CHECK(pair.student().label() == "mirror");
}

TEST_CASE("The window's side by side: the keys move both; a bad pair leaves the reference alone",
          "[app][side_by_side]") {
    const std::filesystem::path dir = testing::scratch_dir() / "shadelab_side_by_side_test";
    std::filesystem::create_directories(dir);
    const auto write = [&](const RenderOptions& o, const std::string& file) {
        const Scene scene = formats::load_scene(kTriangle);
        Trace trace;
        Image image;
        TraceRecorder recorder(trace);
        render(scene, o, image, recorder);
        formats::write_trace(dir / file, trace);
        return (dir / file).string();
    };
    const std::string want = write(gouraud(), "want.sltrace");
    const std::string got = write(gouraud(&kMirroredI), "got.sltrace");
    const std::string big = write(gouraud(nullptr, 96, 72), "big.sltrace");

    AppState s;
    REQUIRE(open_side_by_side(s, want, got, "reference · edge_I", "yours"));
    REQUIRE(s.player.pair);
    CHECK(s.player.message.empty());
    CHECK(s.player.player->label() == "reference · edge_I");
    CHECK(s.player.pair->student().label() == "yours");
    apply_shortcut(s, Shortcut::FirstDifference);
    CHECK(name(*s.player.player) == "scanline y = 4 of triangle 0 of object 0");
    CHECK(name(s.player.pair->student()) == "scanline y = 4 of triangle 0 of object 0");
    s.player.grain = Grain::Pixel;
    apply_shortcut(s, Shortcut::StepForward);  // the first pixel of that row, on both sides
    CHECK(s.player.player->current().kind == Grain::Pixel);
    CHECK(name(s.player.pair->student()) == name(*s.player.player));

    // Different sizes: said in the window; the reference is open, alone.
    AppState t;
    CHECK_FALSE(open_side_by_side(t, want, big));
    CHECK_FALSE(t.player.pair);
    CHECK_FALSE(t.player.player->empty());
    CHECK(t.player.message.find("cannot be compared pixel by pixel") != std::string::npos);
    // A missing file: named.
    AppState u;
    CHECK_FALSE(open_side_by_side(u, want, (dir / "none.sltrace").string()));
    CHECK(u.player.message.find("none.sltrace") != std::string::npos);
    CHECK_FALSE(u.player.player->empty());
    // Opening another file ends the pair.
    REQUIRE(open_in_player(s, want));
    CHECK_FALSE(s.player.pair);
    std::filesystem::remove_all(dir);
}

TEST_CASE("Side by side in headless frames: --compare of a trace beside itself, and of two sizes",
          "[app][side_by_side][imgui]") {
    const testing::HeadlessImGui imgui(1600.0f, 1000.0f);
    const ImU32 error_colour = ImGui::ColorConvertFloat4ToU32(ImVec4(1.00f, 0.45f, 0.40f, 1.0f));
    const std::filesystem::path dir = testing::scratch_dir() / "shadelab_side_by_side_frames";
    std::filesystem::create_directories(dir);
    // The traces as `shadelab render` writes them.
    const auto render_cli = [&](const std::string& size, const std::string& stem) {
        const std::string cmd = std::string("\"") + SHADELAB_CLI + "\" render \"" +
                                kTriangle.string() + "\"" + size + " --out \"" +
                                (dir / (stem + ".png")).string() + "\" --trace \"" +
                                (dir / (stem + ".sltrace")).string() + "\" > /dev/null";
        REQUIRE(std::system(cmd.c_str()) == 0);
        return (dir / (stem + ".sltrace")).string();
    };
    const std::string a = render_cli("", "a"), b = render_cli(" --size 96x72", "b");
    const auto draw = [](AppState& s) {
        for (int frame = 0; frame < 3; ++frame) testing::headless_frame(s);
    };
    {  // `app a.sltrace --compare a.sltrace`: what it prints, both canvases drawn, no message.
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        REQUIRE(open_side_by_side(s, a, a));
        CHECK_THAT(difference_summary(*s.player.pair, Language::English),
                   Catch::Matchers::Contains("no difference: the traces agree record by record"));
        draw(s);
        CHECK(s.player.message.empty());
        CHECK(testing::vertices_of_colour(error_colour) == 0);
        const std::set<TextureId> drawn = testing::textures_drawn();
        REQUIRE(s.player.canvas.texture != 0);
        REQUIRE(s.player.student_canvas.texture != 0);
        CHECK(drawn.count(s.player.canvas.texture) == 1);
        CHECK(drawn.count(s.player.student_canvas.texture) == 1);
        CHECK(gpu[s.player.canvas.texture].rgb == gpu[s.player.student_canvas.texture].rgb);
    }
    {  // `app a.sltrace --compare b.sltrace`: the sizes said (on stderr and in red), a alone.
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        CHECK_FALSE(open_side_by_side(s, a, b));
        draw(s);
        CHECK_FALSE(s.player.pair);
        CHECK_THAT(s.player.message,
                   Catch::Matchers::Contains(b + ": is 96×72 pixels but " + a + " is 48×36"));
        CHECK(testing::vertices_of_colour(error_colour) > 20);
    }
    std::filesystem::remove_all(dir);
}
