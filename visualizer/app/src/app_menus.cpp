// The main menu bar (file, view, help, the two tabs, the font size and language at a click),
// the keyboard shortcuts window, the frame's panels in order (draw_frame), the language shown.
#include <string>

#include <imgui.h>

#include "shadelab/app/app.h"

namespace shadelab::app {

Language effective_language(const AppState& s) {
    return s.japanese_font ? s.view.language : Language::English;
}

void draw_main_menu(AppState& s) {
    // The menu bar cannot wrap: in a narrow window (large text) its labels are Japanese alone.
    Language lang = effective_language(s);
    if (lang == Language::JapaneseEnglish &&
        ImGui::GetMainViewport()->WorkSize.x < 48.0f * ImGui::GetFontSize())
        lang = Language::Japanese;
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu(widget_label(Text::MenuFile, lang).c_str())) {
        if (ImGui::MenuItem(label(Text::MenuOpen, lang).c_str())) {
            s.player.open_dialog = true;
            s.tab = Tab::Player;  // the dialog is the player's: on the explorer it would not show
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu(widget_label(Text::MenuView, lang).c_str())) {
        if (ImGui::BeginMenu(widget_label(Text::MenuLanguage, lang).c_str(), s.japanese_font)) {
            const struct {
                Language l;
                const char* name;
            } choices[] = {{Language::JapaneseEnglish, "日本語 + English"},
                           {Language::Japanese, "日本語"},
                           {Language::English, "English"}};
            for (const auto& c : choices)
                if (ImGui::MenuItem(c.name, "L", s.view.language == c.l)) s.view.language = c.l;
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem(label(Text::KeyLarger, lang).c_str(), "+"))
            apply_shortcut(s, Shortcut::Larger);
        if (ImGui::MenuItem(label(Text::KeySmaller, lang).c_str(), "-"))
            apply_shortcut(s, Shortcut::Smaller);
        if (ImGui::MenuItem(label(Text::KeyReset, lang).c_str(), "0"))
            apply_shortcut(s, Shortcut::ResetSize);
        if (ImGui::MenuItem(label(Text::KeyFullScreen, lang).c_str(), "F11", s.view.full_screen))
            apply_shortcut(s, Shortcut::FullScreen);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu(widget_label(Text::MenuHelp, lang).c_str())) {
        if (ImGui::MenuItem(label(Text::MenuShortcuts, lang).c_str(), "F1", s.view.show_shortcuts))
            apply_shortcut(s, Shortcut::Help);
        if (ImGui::MenuItem(label(Text::MenuQuit, lang).c_str())) apply_shortcut(s, Shortcut::Quit);
        ImGui::EndMenu();
    }
    if (s.platform_menu) s.platform_menu(s, lang);
    // The two tabs: the player and the local-model explorer.
    ImGui::Separator();
    if (ImGui::MenuItem(widget_label(Text::TabPlayer, lang).c_str(), nullptr, s.tab == Tab::Player))
        s.tab = Tab::Player;
    if (ImGui::MenuItem(widget_label(Text::TabExplorer, lang).c_str(), nullptr,
                        s.tab == Tab::Explorer))
        s.tab = Tab::Explorer;
    // Font size and language at a click, for a lecturer at the projector.
    ImGui::Separator();
    // The buttons stay; their caption goes when the bar is short of room.
    if (ImGui::GetMainViewport()->WorkSize.x >= 30.0f * ImGui::GetFontSize())
        ImGui::TextUnformatted(label(Text::MenuFontScale, lang).c_str());
    if (ImGui::SmallButton(" \u2212 ")) apply_shortcut(s, Shortcut::Smaller);
    ImGui::Text("%.1f\u00d7", s.view.font_scale);
    if (ImGui::SmallButton(" + ")) apply_shortcut(s, Shortcut::Larger);
    ImGui::Separator();
    if (s.japanese_font) {
        const std::string lang_button = std::string(to_string(s.view.language)) + " (L)";
        if (ImGui::SmallButton(lang_button.c_str())) apply_shortcut(s, Shortcut::Language);
    }
    ImGui::EndMainMenuBar();
}

void draw_shortcuts_window(AppState& s) {
    if (!s.view.show_shortcuts) return;
    const Language lang = effective_language(s);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    const std::string title = label(Text::MenuShortcuts, lang) + "###shortcuts";
    if (ImGui::Begin(title.c_str(), &s.view.show_shortcuts,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const ShortcutInfo& k : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(k.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(label(k.description, lang).c_str());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

void draw_frame(AppState& s, void (*before_window)()) {
    const auto before = [&] {
        if (before_window) before_window();
    };
    apply_frame_requests(s);
    // The player hides what the lesson's open question asks, from this frame on.
    if (s.lesson.lesson) sync_concealment(s.lesson, s.player);
    before();
    draw_main_menu(s);
    before();
    if (s.tab == Tab::Player)
        draw_player(s);
    else
        draw_local_model_explorer(s);
    before();
    if (s.tab == Tab::Player && s.lesson.lesson) draw_lesson(s);
    before();
    draw_shortcuts_window(s);
}

}  // namespace shadelab::app
