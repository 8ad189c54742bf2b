// Esc in a real ImGui frame loop, headless (no window, no renderer): with a popup open it
// closes the popup and the application keeps running; pressed again, it quits. The frames
// draw the real menu bar and explorer panel too, at 1024 × 768 (support/headless.h).
#include <catch2/catch.hpp>

#include <imgui.h>

#include "app/support/headless.h"
#include "shadelab/app/app.h"

using namespace shadelab::app;

namespace {

// One frame as run_app draws it, with a popup (a colour picker's, say) opened on request.
void frame(AppState& s, bool open_popup) {
    ImGui::NewFrame();
    apply_frame_requests(s);
    draw_main_menu(s);
    draw_local_model_explorer(s);
    ImGui::Begin("probe");
    if (open_popup) ImGui::OpenPopup("picker");
    if (ImGui::BeginPopup("picker")) {
        ImGui::TextUnformatted("a popup");
        ImGui::EndPopup();
    }
    ImGui::End();
    ImGui::Render();
}

}  // namespace

TEST_CASE("Esc with a popup open closes it; Esc again quits", "[app][keys][imgui]") {
    const testing::HeadlessImGui imgui(1024.0f, 768.0f);
    AppState s;
    s.japanese_font = false;  // the default font has no Japanese glyphs
    frame(s, true);
    frame(s, false);
    REQUIRE(any_popup_open());

    apply_shortcut(s, Shortcut::Escape, any_popup_open());
    CHECK_FALSE(s.quit);
    frame(s, false);
    CHECK_FALSE(any_popup_open());  // closed by the next frame
    CHECK_FALSE(s.close_popups);
    CHECK_FALSE(s.quit);

    apply_shortcut(s, Shortcut::Escape, any_popup_open());
    CHECK(s.quit);
}

TEST_CASE("Esc closes the shortcuts window before quitting, in a real frame",
          "[app][keys][imgui]") {
    const testing::HeadlessImGui imgui(1024.0f, 768.0f);
    AppState s;
    s.japanese_font = false;
    s.view.show_shortcuts = true;
    frame(s, false);
    apply_shortcut(s, Shortcut::Escape, any_popup_open());
    CHECK_FALSE(s.view.show_shortcuts);
    CHECK_FALSE(s.quit);
    frame(s, false);
    apply_shortcut(s, Shortcut::Escape, any_popup_open());
    CHECK(s.quit);
}
