// The keyboard shortcuts: what each does (apply_shortcut), Esc closing what is open topmost
// first, and the font scale they change. Each frame loop maps its platform's keys to them.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_internal.h>  // the popup stack: which menus are open, closing them on Esc

#include "app_run.h"

namespace shadelab::app {

void set_font_scale(AppState& s, float scale) {
    // Round to the step, so that + and − return to the same sizes.
    scale = std::round(std::clamp(scale, kMinFontScale, kMaxFontScale) / kFontScaleStep) *
            kFontScaleStep;
    if (std::abs(scale - s.view.font_scale) < 1e-4f) return;
    s.view.font_scale = scale;
    s.fonts_dirty = true;
}

EscapeAction escape_action(const AppState& s, bool popup_open) {
    if (popup_open) return EscapeAction::ClosePopup;
    if (s.view.show_shortcuts) return EscapeAction::CloseShortcuts;
    if (s.view.present) return EscapeAction::LeavePresentation;
    if (s.view.full_screen) return EscapeAction::LeaveFullScreen;
    return EscapeAction::Quit;
}

EscapeAction press_escape(AppState& s, bool popup_open) {
    const EscapeAction a = escape_action(s, popup_open);
    switch (a) {
        case EscapeAction::ClosePopup:
            s.close_popups = true;
            break;
        case EscapeAction::CloseShortcuts:
            s.view.show_shortcuts = false;
            break;
        case EscapeAction::LeavePresentation:
            s.view.present = false;
            break;
        case EscapeAction::LeaveFullScreen:
            s.view.full_screen = false;
            break;
        case EscapeAction::Quit:
            s.quit = true;
            break;
    }
    return a;
}

bool any_popup_open() {
    return ImGui::GetCurrentContext() && ImGui::GetCurrentContext()->OpenPopupStack.Size > 0;
}

void apply_frame_requests(AppState& s) {
    if (s.close_popups) {  // Esc with a menu or popup open: close it, and only it
        ImGui::ClosePopupToLevel(0, true);
        s.close_popups = false;
    }
}

void apply_shortcut(AppState& s, Shortcut k, bool popup_open) {
    switch (k) {
        case Shortcut::Language:
            s.view.language = next_language(s.view.language);
            break;
        case Shortcut::Larger:
            set_font_scale(s, s.view.font_scale + kFontScaleStep);
            break;
        case Shortcut::Smaller:
            set_font_scale(s, s.view.font_scale - kFontScaleStep);
            break;
        case Shortcut::ResetSize:
            set_font_scale(s, kDefaultFontScale);
            break;
        case Shortcut::Help:
            s.view.show_shortcuts = !s.view.show_shortcuts;
            break;
        case Shortcut::FullScreen:
            s.view.full_screen = !s.view.full_screen;
            break;
        case Shortcut::Escape:
            press_escape(s, popup_open);
            break;
        case Shortcut::Quit:
            s.quit = true;
            break;
        case Shortcut::PlayPause:
        case Shortcut::StepForward:
        case Shortcut::StepBack:
        case Shortcut::CoarserForward:
        case Shortcut::CoarserBack:
        case Shortcut::First:
        case Shortcut::Last:
        case Shortcut::FirstDifference:
        case Shortcut::ZoomToStep:
            if (s.tab == Tab::Player) player_shortcut(s.player, int(k));
            break;
        case Shortcut::PageForward:
        case Shortcut::PageBack:
            if (s.tab != Tab::Player || (s.lesson.lesson && !s.view.present)) break;
            player_shortcut(s.player, int(k == Shortcut::PageForward ? Shortcut::StepForward
                                                                     : Shortcut::StepBack));
            break;
        case Shortcut::Bookmark:
            if (s.tab == Tab::Player) s.player.bookmark_popup = true;
            break;
        case Shortcut::NextBookmark:
        case Shortcut::PreviousBookmark:
            if (s.tab == Tab::Player)
                jump_to_bookmark(s.player, k == Shortcut::NextBookmark ? 1 : -1);
            break;
        case Shortcut::SaveBookmarks:
            if (s.player.bookmarks.unsaved) save_bookmarks(s.player);
            break;
        case Shortcut::Present:
            s.view.present = !s.view.present;
            if (s.view.present) s.tab = Tab::Player;
            break;
        case Shortcut::NewNumbers:
            if (s.tab != Tab::Player || !can_draw_new_numbers(s.lesson)) break;
            try {
                new_numbers(s.lesson, s.player);
            } catch (const std::exception& e) {  // the draw failed: the question stays
                s.lesson.message = e.what();
                std::fprintf(stderr, "shadelab app: %s\n", e.what());
            }
            break;
    }
}

namespace run {

// Arrow keys step again while held; the other shortcuts act once per press.
bool repeats(Shortcut k) {
    return k == Shortcut::StepForward || k == Shortcut::StepBack || k == Shortcut::CoarserForward ||
           k == Shortcut::CoarserBack || k == Shortcut::PageForward || k == Shortcut::PageBack;
}

}  // namespace run

}  // namespace shadelab::app
