// Esc closes what is open before it quits; F11 toggles full screen. Plain functions over
// AppState, pressed without a window.
#include <catch2/catch.hpp>

#include "shadelab/app/app.h"

using namespace shadelab::app;

TEST_CASE("Esc closes an open menu or popup first, and only that", "[app][keys]") {
    AppState s;
    s.view.show_shortcuts = true;
    s.view.full_screen = true;
    CHECK(escape_action(s, true) == EscapeAction::ClosePopup);
    CHECK(press_escape(s, true) == EscapeAction::ClosePopup);
    CHECK(s.close_popups);         // the frame loop closes the popup stack
    CHECK(s.view.show_shortcuts);  // nothing else closed
    CHECK(s.view.full_screen);
    CHECK_FALSE(s.quit);
}

TEST_CASE("Esc then closes the shortcuts window, then leaves full screen, then quits",
          "[app][keys]") {
    AppState s;
    s.view.show_shortcuts = true;
    s.view.full_screen = true;
    CHECK(press_escape(s, false) == EscapeAction::CloseShortcuts);
    CHECK_FALSE(s.view.show_shortcuts);
    CHECK(s.view.full_screen);
    CHECK_FALSE(s.quit);
    CHECK(press_escape(s, false) == EscapeAction::LeaveFullScreen);
    CHECK_FALSE(s.view.full_screen);
    CHECK_FALSE(s.quit);
    CHECK(press_escape(s, false) == EscapeAction::Quit);
    CHECK(s.quit);
}

TEST_CASE("Esc quits at once when nothing is open", "[app][keys]") {
    AppState s;
    CHECK(escape_action(s, false) == EscapeAction::Quit);
    apply_shortcut(s, Shortcut::Escape);
    CHECK(s.quit);
}

TEST_CASE("The Escape shortcut passes on whether a popup is open", "[app][keys]") {
    AppState s;
    apply_shortcut(s, Shortcut::Escape, true);
    CHECK(s.close_popups);
    CHECK_FALSE(s.quit);
}

TEST_CASE("F11 toggles full screen, and the shortcut list names Esc and F11", "[app][keys]") {
    AppState s;
    apply_shortcut(s, Shortcut::FullScreen);
    CHECK(s.view.full_screen);
    apply_shortcut(s, Shortcut::FullScreen);
    CHECK_FALSE(s.view.full_screen);
    bool esc = false, f11 = false;
    for (const ShortcutInfo& k : kShortcuts) {
        esc = esc || (k.shortcut == Shortcut::Escape && std::string_view(k.keys) == "Esc");
        f11 = f11 || (k.shortcut == Shortcut::FullScreen && std::string_view(k.keys) == "F11");
    }
    CHECK(esc);
    CHECK(f11);
}
