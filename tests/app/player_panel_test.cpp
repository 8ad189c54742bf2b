// The player's panels as plain functions (formula, algorithm, inspector, profile, keys,
// --seek); in ImGui's frames without a window (support/headless.h), the player window with a
// bad file's message drawn instead of failing; and end to end: the real application under
// Xvfb opens a scene at a step.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "app/support/headless.h"
#include "app/support/scratch.h"
#include "shadelab/app/app.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/app/screenshot.h"
#include "shadelab/course/step_view.h"
#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;

namespace {

const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;
const std::string kTriangle = (kSource / "lessons/scenes/single_triangle.json").string();

bool any_line(const std::vector<std::string>& lines, const std::string& part) {
    for (const std::string& l : lines)
        if (l.find(part) != std::string::npos) return true;
    return false;
}

std::vector<std::string> texts(const std::vector<std::pair<bool, std::string>>& lines) {
    std::vector<std::string> out;
    for (const auto& l : lines) out.push_back(l.second);
    return out;
}

}  // namespace

TEST_CASE("The formula panel shows the step's derivation, as trace show prints it",
          "[app][player][panels]") {
    Player p;
    p.open_file(kTriangle);
    seek_by_text(p, "pixel 20,14");
    const auto lines = formula_panel_text(p, Language::English);
    REQUIRE(lines.size() > 2);
    CHECK_THAT(lines[0].second, Contains("pixel (20, 14)"));
    CHECK_FALSE(lines[0].first);
    // The rest is derive_pixel's text, line for line (the numbers worked by hand in
    // tests/CMakeLists.txt: I_p = (0.860, 0.576, 0.292)).
    const std::vector<std::string> want = derive_pixel(p.trace(), p.current().record);
    const std::vector<std::string> got = texts(lines);
    CHECK(std::vector<std::string>(got.begin() + 1, got.end()) == want);
    CHECK(any_line(got,
                   "= (0.746, 0.499, 0.253) · 0.1196 + (0.875, 0.586, 0.297) · 0.8804 = "
                   "(0.860, 0.576, 0.292)"));
    // Formula lines are marked: the I_p line is one, the heading statement is not.
    bool ip_marked = false;
    for (const auto& [formula, text] : lines)
        if (text.find("I_p = I_a (x_b − x_p)/(x_b − x_a)") != std::string::npos)
            ip_marked = formula;
    CHECK(ip_marked);
    // In Japanese the words change, the numbers do not.
    const auto ja = texts(formula_panel_text(p, Language::Japanese));
    CHECK(any_line(ja, "画素 (20, 14)"));
    CHECK(any_line(ja, "(0.860, 0.576, 0.292)"));
}

// A run of two or more Latin letters: an English word (notation such as "y" or "I_p" is one
// letter, or a letter and a subscript).
bool has_english_word(const std::string& text) {
    int run = 0;
    for (const char c : text) {
        run = ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) ? run + 1 : 0;
        if (run >= 2) return true;
    }
    return false;
}

TEST_CASE("The step's heading in Japanese names the step in Japanese, as lesson show does",
          "[app][player][panels]") {
    Player p;
    p.open_file(kTriangle);
    const auto heading = [&](Language l) { return formula_panel_text(p, l).at(0).second; };
    const std::string of = " / " + std::to_string(p.step_count() - 1) + " · ";
    seek_by_text(p, "scanline 14");
    const std::string k = "ステップ " + std::to_string(p.step_index());
    CHECK(heading(Language::Japanese) == k + of + "走査線: 物体 0 の三角形 0 の走査線 y = 14");
    // The grain is not said twice when the name starts with it.
    CHECK(heading(Language::English) == "step " + std::to_string(p.step_index()) + of +
                                            "scanline y = 14 of triangle 0 of object 0");
    // ja+en: the grain in both languages, the name (which has room for one) in Japanese.
    CHECK(heading(Language::JapaneseEnglish) ==
          "ステップ (step) " + std::to_string(p.step_index()) + of +
              "走査線 (scanline): 物体 0 の三角形 0 の走査線 y = 14");
    seek_by_text(p, "pixel 20,14");
    CHECK(heading(Language::Japanese) ==
          "ステップ " + std::to_string(p.step_index()) + of + "画素 (20, 14)");
    CHECK(heading(Language::English) ==
          "step " + std::to_string(p.step_index()) + of + "pixel (20, 14)");
    // Every kind of step, in Japanese: no English word.
    for (const char* at : {"object 0", "vertex 1", "triangle 0", "scanline 14", "pixel 20,14"}) {
        seek_by_text(p, at);
        INFO(at << ": " << heading(Language::Japanese));
        CHECK_FALSE(has_english_word(heading(Language::Japanese)));
    }
    p.seek(1);  // a normal averaging
    CHECK_FALSE(has_english_word(heading(Language::Japanese)));
    // Presentation mode's own heading, as drawn in a headless frame in Japanese.
    const testing::HeadlessImGui imgui(1024.0f, 768.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    REQUIRE(open_in_player(s, kTriangle));
    seek_by_text(*s.player.player, "scanline 14");
    s.view.language = Language::Japanese;
    apply_shortcut(s, Shortcut::Present);
    const std::string text = testing::frame_text(s);
    const std::string first = text.substr(0, text.find('\n'));
    CHECK_THAT(first, Contains("走査線: 物体 0 の三角形 0 の走査線 y = 14"));
    CHECK_FALSE(has_english_word(first));
}

// A line without its indentation.
std::string trimmed(const std::string& line) {
    const std::size_t start = line.find_first_not_of(' ');
    return start == std::string::npos ? "" : line.substr(start);
}

TEST_CASE("The formula panel opens at the step's own line: I_p, x_a, N_v",
          "[app][player][panels]") {
    const struct {
        const char* scene;
        const char* at;  // a --seek text, or "normal" for the first normal averaging
        const char* opens;
    } cases[] = {{"single_triangle", "pixel 20,14", "I_p = "},
                 {"single_triangle", "scanline 14", "x_a = x_1 (y_p"},
                 {"four_spheres", "pixel 300,380", "I_p = "},
                 {"four_spheres", "scanline of pixel 300,380", "x_a = x_1 (y_p"},
                 {"four_spheres", "normal", "N_v = "}};
    Player triangle, spheres;  // each traced once
    triangle.open_file(kSource / "lessons/scenes/single_triangle.json");
    spheres.open_file(kSource / "lessons/scenes/four_spheres.json");
    for (const auto& c : cases)
        for (Language lang : {Language::English, Language::Japanese}) {
            Player& p = std::string(c.scene) == "four_spheres" ? spheres : triangle;
            if (std::string(c.at) == "normal") {
                p.seek(0);
                REQUIRE(p.step(Grain::Normal, 1));
            } else if (std::string(c.at).rfind("scanline of ", 0) == 0) {
                seek_by_text(p, std::string(c.at).substr(12));
                REQUIRE(p.step(Grain::Scanline, -1));  // the pixel's own scanline
            } else {
                seek_by_text(p, c.at);
            }
            const auto lines = formula_panel_text(p, lang);
            const std::size_t focus = formula_focus_line(p, lang);
            INFO(c.scene << " at " << c.at << ", " << to_string(lang));
            REQUIRE(focus >= 1);  // 0 is the heading; the lines before it are folded
            REQUIRE(focus < lines.size());
            CHECK_THAT(trimmed(lines[focus].second), Catch::Matchers::StartsWith(c.opens));
            CHECK(lines[focus].first);               // a formula's line
            for (std::size_t i = 1; i < focus; ++i)  // the first of its kind
                CHECK_THAT(trimmed(lines[i].second), !Catch::Matchers::StartsWith(c.opens));
        }
    // Drawn (the normal window and presentation mode): the step's own line is in view as the
    // panel opens, right under its heading, the step's name and the fold.
    const testing::HeadlessImGui imgui(1600.0f, 1000.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    s.view.language = Language::English;
    REQUIRE(open_in_player(s, kTriangle));
    seek_by_text(*s.player.player, "pixel 20,14");
    layout_probe().enabled = true;
    for (bool present : {false, true}) {
        s.view.present = present;
        for (int i = 0; i < 2; ++i) {
            layout_probe().clear();
            testing::headless_frame(s);
        }
        INFO((present ? "presenting" : "the window"));
        const ProbedControl* focus = nullptr;
        for (const ProbedControl& c : layout_probe().controls)
            if (c.id == "formula focus line") focus = &c;
        REQUIRE(focus);
        const float line = ImGui::GetTextLineHeightWithSpacing();
        CHECK(focus->rect.y0 >= focus->visible.y0);
        // Heading, separator, step name (two rows at most), fold: at most 6 lines down.
        CHECK(focus->rect.y0 <= focus->visible.y0 + 6.0f * line);
        CHECK(focus->rect.y1 <= focus->visible.y1);
    }
    layout_probe().enabled = false;
}

TEST_CASE("The side views parse from their option names, and nothing else does", "[app][player]") {
    CHECK(parse_player_view("inspector") == PlayerView::Inspector);
    CHECK(parse_player_view("parameters") == PlayerView::Parameters);
    CHECK(parse_player_view("normals") == PlayerView::Normals);
    CHECK(parse_player_view("lighting") == PlayerView::Lighting);
    CHECK(parse_player_view("compare") == PlayerView::Compare);
    CHECK_FALSE(parse_player_view("Inspector"));
    CHECK_FALSE(parse_player_view(""));
}

TEST_CASE("The algorithm panel lights the line of the current step", "[app][player][panels]") {
    // Each mode has a line for each grain, and the scanline's first line is x_a's formula.
    for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
        for (int g = 0; g < kGrainCount; ++g) {
            const int line = algorithm_current_line(m, Grain(g));
            REQUIRE(line >= 0);
            CHECK(algorithm_lines(m)[std::size_t(line)].grain == Grain(g));
        }
    const auto& gouraud = algorithm_lines(ShadingMode::Gouraud);
    CHECK(gouraud[std::size_t(algorithm_current_line(ShadingMode::Gouraud, Grain::Scanline))]
              .formula == Formula::EdgeXa);
    CHECK(
        gouraud[std::size_t(algorithm_current_line(ShadingMode::Gouraud, Grain::Pixel))].formula ==
        Formula::Span);
    const auto& phong = algorithm_lines(ShadingMode::Phong);
    CHECK(phong[std::size_t(algorithm_current_line(ShadingMode::Phong, Grain::Pixel))].formula ==
          Formula::NormalSpan);
    Player p;
    p.open_file(kTriangle);
    CHECK(current_mode(p) == ShadingMode::Gouraud);  // the scene's mode
    p.settings().shading = ShadingMode::Phong;
    p.retrace();
    CHECK(current_mode(p) == ShadingMode::Phong);
}

TEST_CASE("The inspector lists every record at a pixel and derives the one that set it",
          "[app][player][panels]") {
    Player p;
    p.open_file(kTriangle);
    const auto lines = inspector_text(p, 20, 14, Language::English);
    CHECK(any_line(lines, "I_p = (0.860, 0.576, 0.292)  written"));
    CHECK(any_line(lines, "pixel (20, 14): centre (x_p, y_p) = (20.5, 14.5)"));
    CHECK(any_line(inspector_text(p, 0, 0, Language::English), "no record"));
    // Two spheres' worth of overlap: the coarse sphere's back faces are hidden records.
    Player q;
    q.open_file(kSource / "lessons/scenes/coarse_sphere.json");
    const Trace& t = q.trace();
    bool found_hidden = false;
    for (std::uint32_t i = 0; i < t.pixels.size() && !found_hidden; ++i) {
        if (t.pixels[i].flags & PixelDepthPass) continue;
        const PixelPlace at = locate_pixel(t, i);
        const auto text = inspector_text(q, at.x, at.y, Language::English);
        found_hidden = any_line(text, "hidden");
        CHECK(q.records_at(at.x, at.y).size() >= 2);
    }
    CHECK(found_hidden);
}

namespace {
// The comparison's profile (player_side_views.cpp): course::row_profile's columns, each
// (R + G + B)/3 of its I_p.
std::vector<float> compare_profile(const Image& image, int y) {
    std::vector<float> out;
    for (const course::RowSample& col : course::row_profile(image, y).columns)
        out.push_back((col.I_p.r + col.I_p.g + col.I_p.b) / 3.0f);
    return out;
}
}  // namespace

TEST_CASE("The row profile is (R + G + B)/3 of each column", "[app][player][panels]") {
    Image img;
    img.width = 3;
    img.height = 2;
    img.color = {glm::vec3(0.0f),
                 glm::vec3(0.3f, 0.6f, 0.9f),
                 glm::vec3(1.0f, 0.0f, 0.5f),
                 glm::vec3(0.1f),
                 glm::vec3(0.2f),
                 glm::vec3(0.3f)};
    img.depth.assign(6, 0.5f);
    // Row 0: 0, (0.3 + 0.6 + 0.9)/3 = 0.6, (1 + 0 + 0.5)/3 = 0.5.
    const std::vector<float> r0 = compare_profile(img, 0);
    REQUIRE(r0.size() == 3);
    CHECK(r0[0] == Approx(0.0f));
    CHECK(r0[1] == Approx(0.6f));
    CHECK(r0[2] == Approx(0.5f));
    CHECK(compare_profile(img, 1)[2] == Approx(0.3f));
    CHECK(compare_profile(img, 2).empty());
}

TEST_CASE("The comparison's profile is bit for bit the player's former own, on every column",
          "[app][player][panels]") {
    // The player's row_profile before it used the course module's, as it was written.
    const auto former = [](const Image& image, int y) {
        std::vector<float> out;
        if (y < 0 || y >= image.height) return out;
        out.reserve(std::size_t(image.width));
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 c = image.color[std::size_t(y) * image.width + x];
            out.push_back((c.r + c.g + c.b) / 3.0f);
        }
        return out;
    };
    const Scene scene = formats::load_scene(kSource / "lessons/scenes/coarse_sphere.json");
    RenderOptions ro;
    ro.width = 96;
    ro.height = 72;
    ro.shadows = true;
    std::size_t columns = 0, differing = 0;
    for (const course::ModeRender& m : course::compare_modes(scene, ro)) {
        INFO(to_string(m.mode));
        for (int y = -1; y <= m.image.height; ++y) {  // and the rows outside: none
            const std::vector<float> now = compare_profile(m.image, y), then = former(m.image, y);
            REQUIRE(now.size() == then.size());
            for (std::size_t x = 0; x < now.size(); ++x)
                differing +=
                    std::bit_cast<std::uint32_t>(now[x]) != std::bit_cast<std::uint32_t>(then[x]);
            columns += now.size();
        }
    }
    CHECK(columns == 3u * 96u * 72u);
    CHECK(differing == 0);
}

TEST_CASE("The player's keys step at the grain and the next coarser one", "[app][player][keys]") {
    AppState s;
    s.tab = Tab::Player;
    Player& p = *s.player.player;
    p.open_file(kTriangle);
    s.player.grain = Grain::Scanline;
    apply_shortcut(s, Shortcut::First);
    CHECK(p.step_index() == 0);
    apply_shortcut(s, Shortcut::StepForward);
    CHECK(p.current() == Step{Grain::Scanline, 0});
    apply_shortcut(s, Shortcut::StepForward);
    CHECK(p.current() == Step{Grain::Scanline, 1});
    apply_shortcut(s, Shortcut::StepBack);
    CHECK(p.current() == Step{Grain::Scanline, 0});
    apply_shortcut(s, Shortcut::CoarserBack);  // Shift+←: the previous triangle
    CHECK(p.current() == Step{Grain::Triangle, 0});
    apply_shortcut(s, Shortcut::Last);
    CHECK(p.step_index() == p.step_count() - 1);
    apply_shortcut(s, Shortcut::PlayPause);  // at the end: play starts again from the top
    CHECK(s.player.playing);
    CHECK(p.step_index() == 0);
    advance_player(s, 0.1);  // 30 steps/s × 0.1 s = 3 scanlines
    CHECK(p.current() == Step{Grain::Scanline, 2});
    // On the explorer's tab the player's keys do nothing.
    s.tab = Tab::Explorer;
    apply_shortcut(s, Shortcut::First);
    CHECK(p.current() == Step{Grain::Scanline, 2});
}

TEST_CASE("Seeking by text (--seek) names steps by meaning and refuses what is not there",
          "[app][player][errors]") {
    Player p;
    p.open_file(kTriangle);
    seek_by_text(p, "scanline 14");
    CHECK(p.current().kind == Grain::Scanline);
    CHECK(p.trace().scanlines[p.current().record].y == 14);
    seek_by_text(p, "scanline 20 of triangle 0");  // the single triangle spans rows 4..28
    CHECK(p.current().kind == Grain::Scanline);
    CHECK(p.trace().scanlines[p.current().record].y == 20);
    seek_by_text(p, "triangle 0");
    CHECK(p.current() == Step{Grain::Triangle, 0});
    seek_by_text(p, "vertex 2");
    CHECK(p.current().kind == Grain::Vertex);
    CHECK(p.trace().vertices[p.current().record].vertex == 2);
    seek_by_text(p, "12");
    CHECK(p.step_index() == 12);
    seek_by_text(p, "end");
    CHECK(p.step_index() == p.step_count() - 1);
    const auto refused = [&](const std::string& text, const std::string& says) {
        try {
            seek_by_text(p, text);
            FAIL("accepted " << text);
        } catch (const InputError& e) {
            CHECK(e.code() == ErrorCode::BadArgument);
            CHECK_THAT(e.what(), Contains("--seek"));
            CHECK_THAT(e.what(), Contains(says));
        }
    };
    refused("triangle 5", "triangle 5 of object 0 is not in the trace");
    refused("scanline 99", "no scanline at row 99");
    refused("999999", "the trace has steps 0..");
    refused("row 3", "not a step");
    refused("scanline 14 of triangle 3", "triangle 3 of object 0 is not in the trace");
    refused("scanline 14 of triangle x", "the triangle is not a number");
    refused("pixel 20,14 of triangle 0", "only a scanline is named \"of triangle T\"");
    refused("pixel 0,0", "pixel (0, 0) is not in the trace; no triangle drew there");  // background
}

// --- end to end, under Xvfb ---------------------------------------------------------------
namespace {

// Runs the real command line; skips the test (exit 77) without xvfb-run.
int run_app(const std::string& args, const std::string& png, std::string& stderr_text) {
    const std::string exe = SHADELAB_CLI;
    REQUIRE(std::filesystem::exists(exe));
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
        std::printf("SKIPPED: xvfb-run is not installed (Debian packages xvfb and xauth)\n");
        std::fflush(stdout);
        std::exit(SHADELAB_SKIP_CODE);
    }
    const std::string err = png + ".stderr";
    std::filesystem::remove(png);
    const std::string cmd = "xvfb-run -a -s \"-screen 0 1280x800x24\" \"" + exe + "\" app " + args +
                            " --width 1280 --height 800 --lang en --frames 3 --screenshot \"" +
                            png + "\" > /dev/null 2> \"" + err + "\"";
    const int code = std::system(cmd.c_str());
    std::ifstream in(err);
    stderr_text.assign(std::istreambuf_iterator<char>(in), {});
    return code;
}

// Pixels of the error text's colour (player_panel.cpp kError: 1.00, 0.45, 0.40 → 255, 115, 102).
int error_coloured_pixels(const std::string& png) {
    int w = 0, h = 0, n = 0;
    stbi_uc* img = stbi_load(png.c_str(), &w, &h, &n, 3);
    REQUIRE(img != nullptr);
    int count = 0;
    for (int i = 0; i < w * h; ++i)
        if (img[3 * i] == 255 && img[3 * i + 1] == 115 && img[3 * i + 2] == 102) ++count;
    stbi_image_free(img);
    return count;
}

}  // namespace

TEST_CASE("shadelab app FILE opens the player at a step under Xvfb", "[app][e2e][player]") {
    const auto dir = testing::scratch_dir();
    std::string err;
    const std::string good = (dir / "shadelab_e2e_player.png").string();
    REQUIRE(run_app("\"" + kTriangle + "\" --seek \"pixel 20,14\" --grain pixel", good, err) == 0);
    CHECK(err.find("shadelab app:") == std::string::npos);
    CHECK(error_coloured_pixels(good) == 0);
    CHECK(read_png_stats(good).ok);
    CHECK(read_png_stats(good).distinct_colours > 50);
}

TEST_CASE("The player window in headless frames: a bad file is shown, not fatal",
          "[app][player][imgui]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    const auto dir = testing::scratch_dir();
    const ImU32 error_colour = ImGui::ColorConvertFloat4ToU32(ImVec4(1.00f, 0.45f, 0.40f, 1.0f));
    // `shadelab app FILE`: the file opened (launch: open_in_player), then 3 frames.
    const auto open_and_draw = [](AppState& s, const std::string& file) {
        const bool opened = open_in_player(s, file);
        for (int frame = 0; frame < 3; ++frame) testing::headless_frame(s);
        return opened;
    };
    {  // A good file: the canvas drawn, no message.
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        REQUIRE(open_and_draw(s, kTriangle));
        CHECK(s.player.message.empty());
        CHECK(testing::vertices_of_colour(error_colour) == 0);
        REQUIRE(s.player.canvas.texture != 0);
        CHECK(testing::textures_drawn().count(s.player.canvas.texture) == 1);
        CHECK(gpu[s.player.canvas.texture].w == s.player.player->width());
        CHECK(gpu[s.player.canvas.texture].rgb == s.player.canvas.display);
    }
    // A missing file, a non-trace and a broken scene: the window draws on, the message (what
    // stderr says after "shadelab app: ") names the file and the problem, drawn in red.
    const std::string missing = (dir / "shadelab_no_such.sltrace").string();
    std::filesystem::remove(missing);
    const std::string junk = (dir / "shadelab_e2e_junk.sltrace").string();
    std::ofstream(junk, std::ios::binary) << "this is not a trace, it is plain text........";
    const std::string broken = (kSource / "tests/formats/data/negative_radius.json").string();
    // A real trace from the command line, then cut in half, then made version 4.
    const std::string traced = (dir / "shadelab_e2e_good.sltrace").string();
    const std::string render = std::string("\"") + SHADELAB_CLI + "\" render \"" + kTriangle +
                               "\" --out \"" + (dir / "shadelab_e2e_good.png").string() +
                               "\" --trace \"" + traced + "\" > /dev/null";
    REQUIRE(std::system(render.c_str()) == 0);
    std::string bytes;
    {
        std::ifstream in(traced, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    REQUIRE(bytes.size() > 64);
    const std::string cut = (dir / "shadelab_e2e_cut.sltrace").string();
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const std::string newer = (dir / "shadelab_e2e_newer.sltrace").string();
    bytes[8] = 5;  // the u32 version at byte 8 (docs/trace-format.md); 2 to 4 are read
    std::ofstream(newer, std::ios::binary) << bytes;
    const struct {
        std::string file, says;
    } cases[] = {{missing, "no such file"},
                 {junk, "not a ShadeLab trace"},
                 {broken, "/objects/0/radius"},
                 {cut, "ends"},
                 {newer, "version 5 is newer"}};
    for (const auto& c : cases) {
        INFO(c.file);
        testing::RecordingGpu gpu;
        AppState s;
        s.japanese_font = false;
        s.player.gpu = &gpu;
        CHECK_FALSE(open_and_draw(s, c.file));
        CHECK(s.tab == Tab::Player);
        CHECK_THAT(s.player.message, Contains(c.file));
        CHECK_THAT(s.player.message, Contains(c.says));
        CHECK(testing::vertices_of_colour(error_colour) > 20);
    }
    for (const std::string& f : {junk, traced, cut, newer}) std::filesystem::remove(f);
}
