// The player's window laid out in ImGui's headless frames with the application's own fonts
// (IPAexGothic at 22 px × the font scale), at 1024 × 768, 1280 × 720, 1600 × 1000 and
// 1920 × 1080, font scales 1.0, 1.5 and 2.0, in ja, en and ja+en: every control the frame
// laid out lies inside the window and inside the part of its panel that is shown (nothing cut
// at a panel's edge; in a panel that scrolls up and down, across), no tab's caption is shrunk, and
// no two canvas labels overlap or leave the canvas (layout_probe.h). The presentation mode the
// same, up to 4K and font scale 2.5.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include <imgui.h>

#include "app/support/headless.h"
#include "shadelab/app/app.h"
#include "shadelab/app/fonts.h"
#include "shadelab/app/layout_probe.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {

const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;

constexpr float kSlack = 0.5f;  // ImGui rounds some edges to half pixels

bool inside(const ProbeRect& r, const ProbeRect& outer) {
    return r.x0 >= outer.x0 - kSlack && r.y0 >= outer.y0 - kSlack && r.x1 <= outer.x1 + kSlack &&
           r.y1 <= outer.y1 + kSlack;
}
bool overlap(const ProbeRect& a, const ProbeRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
std::string str(const ProbeRect& r) {
    std::ostringstream o;
    o << "(" << r.x0 << ", " << r.y0 << ")–(" << r.x1 << ", " << r.y1 << ")";
    return o.str();
}

// The frame's controls and labels checked against a w × h window; returns the failures.
std::vector<std::string> layout_failures(float w, float h) {
    std::vector<std::string> out;
    const ProbeRect window{0, 0, w, h};
    const LayoutProbe& p = layout_probe();
    for (ProbedControl c : p.controls) {
        if (c.scrolls_y) {  // a panel that scrolls: only its width must fit, and in the window
            c.rect.y0 = c.rect.y1 = std::clamp(c.rect.y0, c.visible.y0, c.visible.y1);
            c.visible.y0 = std::max(c.visible.y0, 0.0f);
        }
        if (!inside(c.rect, window))
            out.push_back(c.id + " " + str(c.rect) + " leaves the window");
        else if (!inside(c.rect, c.visible))
            out.push_back(c.id + " " + str(c.rect) + " is cut at its panel " + str(c.visible));
        if (c.need_w > 0 && c.rect.x1 - c.rect.x0 + kSlack < c.need_w)
            out.push_back(c.id + " is shrunk below its caption");
    }
    for (std::size_t i = 0; i < p.labels.size(); ++i) {
        const ProbedLabel& a = p.labels[i];
        if (!inside(a.rect, a.canvas))
            out.push_back("label \"" + a.text + "\" " + str(a.rect) + " leaves the canvas " +
                          str(a.canvas));
        for (std::size_t j = i + 1; j < p.labels.size(); ++j)
            if (overlap(a.rect, p.labels[j].rect))
                out.push_back("labels \"" + a.text + "\" and \"" + p.labels[j].text + "\" overlap");
    }
    return out;
}

// The application's fonts at `scale`, as the window builds them.
void fonts_at(AppState& s, float scale) {
    static const FontFaces faces{find_japanese_font(), find_symbol_font()};
    static const ImGuiStyle base = [] {
        ImGuiStyle st;
        ImGui::StyleColorsDark(&st);
        return st;
    }();
    s.view.font_scale = scale;
    build_font_atlas(s, faces, base);
}

void frames_at(AppState& s, float w, float h, int n = 3) {
    ImGui::GetIO().DisplaySize = ImVec2(w, h);
    layout_probe().enabled = true;
    for (int i = 0; i < n; ++i) {
        layout_probe().clear();
        testing::headless_frame(s);
    }
}

struct Size {
    float w, h;
};
const Size kSizes[] = {{1024, 768}, {1280, 720}, {1600, 1000}, {1920, 1080}};
const Language kLanguages[] = {Language::Japanese, Language::English, Language::JapaneseEnglish};

}  // namespace

TEST_CASE("The player's window: no control cut and no labels stacked, 1024 × 768 to 1920 × 1080",
          "[app][player][layout][imgui]") {
    const testing::HeadlessImGui imgui(1024.0f, 768.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    REQUIRE(open_in_player(s, (kSource / "lessons/scenes/single_triangle.json").string()));
    seek_by_text(*s.player.player, "pixel 20,14");
    s.player.grain = Grain::Pixel;
    s.player.inspect_x = 20;
    s.player.inspect_y = 14;
    for (float scale : {1.0f, 1.5f, 2.0f}) {
        fonts_at(s, scale);
        REQUIRE(s.japanese_font);  // the layout is checked with the Japanese face
        for (const Size& z : kSizes)
            for (Language lang : kLanguages) {
                s.view.language = lang;
                frames_at(s, z.w, z.h);
                INFO(z.w << " × " << z.h << ", font scale " << scale << ", " << to_string(lang));
                const LayoutProbe& p = layout_probe();
                // The frame laid out the menu, the timeline, the tabs, the inspector's lines
                // and the labels of the pixel step (1, 2, 3, a, b, y_p, P).
                CHECK(p.controls.size() > 30);
                CHECK(p.labels.size() == 7);
                const std::vector<std::string> bad = layout_failures(z.w, z.h);
                for (const std::string& b : bad) FAIL_CHECK(b);
            }
    }
}

TEST_CASE("Presentation mode: nothing cut from 1024 × 768 to 4K at font scales 1.0–2.5",
          "[app][player][layout][imgui]") {
    const testing::HeadlessImGui imgui(1024.0f, 768.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    REQUIRE(open_in_player(s, (kSource / "lessons/scenes/single_triangle.json").string()));
    seek_by_text(*s.player.player, "pixel 20,14");
    apply_shortcut(s, Shortcut::Present);
    REQUIRE(s.view.present);
    const Size sizes[] = {{1024, 768}, {1920, 1080}, {3840, 2160}};
    for (float scale : {1.0f, 1.5f, 2.5f}) {
        fonts_at(s, scale);
        for (const Size& z : sizes)
            for (Language lang : {Language::Japanese, Language::English}) {
                s.view.language = lang;
                frames_at(s, z.w, z.h);
                INFO(z.w << " × " << z.h << ", font scale " << scale << ", " << to_string(lang));
                const LayoutProbe& p = layout_probe();
                // No menu: the heading, the way out, the canvas, the formula, the thin bar.
                bool menu = false, formula = false, scrub = false;
                for (const ProbedControl& c : p.controls) {
                    menu |= c.id.rfind("menu", 0) == 0;
                    formula |= c.id == "presentation formula";
                    scrub |= c.id == "scrub";
                }
                CHECK_FALSE(menu);
                CHECK(formula);
                CHECK(scrub);
                CHECK(p.labels.size() == 7);
                for (const std::string& b : layout_failures(z.w, z.h)) FAIL_CHECK(b);
            }
    }
    // Esc leaves it (before quitting), Page Down is the next step.
    CHECK(escape_action(s, false) == EscapeAction::LeavePresentation);
}

TEST_CASE("Canvas labels at zoom 1, 2, 4 and 8: apart and on the canvas, two scenes",
          "[app][player][layout][labels][imgui]") {
    const testing::HeadlessImGui imgui(1600.0f, 1000.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    const struct {
        const char* scene;
        int x, y;  // the pixel step, and its scanline
    } cases[] = {{"lessons/scenes/single_triangle.json", 20, 14},
                 {"lessons/scenes/four_spheres.json", 300, 380}};
    // The normal window, and presentation mode at a projector's size and text.
    const struct {
        bool present;
        float w, h, scale;
    } windows[] = {{false, 1600, 1000, 1.0f}, {true, 1024, 768, 1.5f}};
    for (const auto& c : cases) {
        REQUIRE(open_in_player(s, (kSource / c.scene).string()));
        for (const auto& win : windows) {
            fonts_at(s, win.scale);
            s.view.present = win.present;
            for (const char* grain : {"pixel", "scanline"}) {
                const std::string pixel =
                    "pixel " + std::to_string(c.x) + "," + std::to_string(c.y);
                const std::string at = std::string(grain) + " of " + pixel;
                seek_by_text(*s.player.player, pixel);
                if (std::string(grain) == "scanline")  // the pixel's own scanline
                    REQUIRE(s.player.player->step(Grain::Scanline, -1));
                for (float zoom : {1.0f, 2.0f, 4.0f, 8.0f}) {
                    s.player.zoom = zoom;  // canvas pixels per image pixel, centred on P
                    s.player.pan_x = float(c.x) + 0.5f;
                    s.player.pan_y = float(c.y) + 0.5f;
                    frames_at(s, win.w, win.h);
                    const LayoutProbe& p = layout_probe();
                    INFO(c.scene << " at " << at << ", zoom " << zoom
                                 << (win.present ? ", presenting" : "") << ": " << p.labels.size()
                                 << " labels");
                    // At least P (at a pixel), y_p, a and b: the labels whose points are on
                    // the canvas (zoomed in, a vertex may be off it).
                    CHECK(p.labels.size() >= (std::string(grain) == "pixel" ? 4u : 3u));
                    for (std::size_t i = 0; i < p.labels.size(); ++i) {
                        const ProbedLabel& a = p.labels[i];
                        if (!inside(a.rect, a.canvas))
                            FAIL_CHECK("label \"" << a.text << "\" " << str(a.rect)
                                                  << " leaves the canvas " << str(a.canvas));
                        for (std::size_t j = i + 1; j < p.labels.size(); ++j)
                            if (overlap(a.rect, p.labels[j].rect))
                                FAIL_CHECK("labels \"" << a.text << "\" and \"" << p.labels[j].text
                                                       << "\" overlap");
                    }
                }
            }
        }
    }
}
