// The main menu bar (file, view, help, the two tabs, the font size and language at a click),
// the keyboard shortcuts window, the frame's panels in order (draw_frame), the language shown.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <imgui.h>

#include "player_ui.h"
#include "shadelab/app/app.h"
#include "shadelab/app/layout_probe.h"

namespace shadelab::app {

Language effective_language(const AppState& s) {
    return s.japanese_font ? s.view.language : Language::English;
}

namespace {

// What the bar holds after its menus, in order: each fits on the bar or goes, with all after
// it, into the "»" menu at the bar's end, so that nothing is cut in a narrow window.
struct BarItem {
    float width;                    // on the bar, with its spacing
    std::function<void()> on_bar;   // draws it on the bar
    std::function<void()> in_menu;  // draws it as an item of the "»" menu
};

float menu_width(const std::string& text) {
    const ImGuiStyle& st = ImGui::GetStyle();
    return ImGui::CalcTextSize(text.c_str(), nullptr, true).x + 2.0f * st.ItemSpacing.x;
}
float small_button_width(const std::string& text) {
    const ImGuiStyle& st = ImGui::GetStyle();
    return ImGui::CalcTextSize(text.c_str(), nullptr, true).x + 2.0f * st.FramePadding.x +
           st.ItemSpacing.x;
}

}  // namespace

void draw_main_menu(AppState& s) {
    // In a narrow window (large text) the bar's labels are Japanese alone; what does not fit
    // folds into the "»" menu.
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
        player_ui::bookmark_menu_items(s, lang);
        ImGui::EndMenu();
    }
    probe_item("menu File");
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
        if (ImGui::MenuItem(label(Text::KeyPresent, lang).c_str(), "P", s.view.present))
            apply_shortcut(s, Shortcut::Present);
        ImGui::EndMenu();
    }
    probe_item("menu View");
    if (ImGui::BeginMenu(widget_label(Text::MenuHelp, lang).c_str())) {
        if (ImGui::MenuItem(label(Text::MenuShortcuts, lang).c_str(), "F1", s.view.show_shortcuts))
            apply_shortcut(s, Shortcut::Help);
        if (ImGui::MenuItem(label(Text::MenuQuit, lang).c_str())) apply_shortcut(s, Shortcut::Quit);
        ImGui::EndMenu();
    }
    probe_item("menu Help");
    if (s.platform_menu) s.platform_menu(s, lang);  // the web edition's own menu
    // The two tabs (the player and the local-model explorer), then the font size and the
    // language at a click, for a lecturer at the projector.
    const ImGuiStyle& st = ImGui::GetStyle();
    const float separator = st.ItemSpacing.x + 1.0f;
    std::vector<BarItem> items;
    const auto tab = [&](Tab t, Text name, const char* id, bool first) {
        const std::string text = widget_label(name, lang);
        items.push_back({menu_width(text) + (first ? separator : 0.0f),
                         [&s, t, text, id, first] {
                             if (first) ImGui::Separator();
                             if (ImGui::MenuItem(text.c_str(), nullptr, s.tab == t)) s.tab = t;
                             probe_item(id);
                         },
                         [&s, t, text] {
                             if (ImGui::MenuItem(text.c_str(), nullptr, s.tab == t)) s.tab = t;
                         }});
    };
    tab(Tab::Player, Text::TabPlayer, "menu tab player", true);
    tab(Tab::Explorer, Text::TabExplorer, "menu tab explorer", false);
    const std::string caption = label(Text::MenuFontScale, lang);
    char value[32];
    std::snprintf(value, sizeof value, "%.1f\u00d7", double(s.view.font_scale));
    const std::string scale_text = value;
    items.push_back({separator + ImGui::CalcTextSize(caption.c_str()).x + st.ItemSpacing.x +
                         small_button_width(" \u2212 ") + ImGui::CalcTextSize(value).x +
                         st.ItemSpacing.x + small_button_width(" + "),
                     [&s, caption, scale_text] {
                         ImGui::Separator();
                         ImGui::TextUnformatted(caption.c_str());
                         probe_item("menu font caption");
                         if (ImGui::SmallButton(" \u2212 ")) apply_shortcut(s, Shortcut::Smaller);
                         probe_item("menu font smaller");
                         ImGui::TextUnformatted(scale_text.c_str());
                         probe_item("menu font scale");
                         if (ImGui::SmallButton(" + ")) apply_shortcut(s, Shortcut::Larger);
                         probe_item("menu font larger");
                     },
                     [&s, caption, scale_text, lang] {
                         ImGui::TextDisabled("%s %s", caption.c_str(), scale_text.c_str());
                         if (ImGui::MenuItem(label(Text::KeySmaller, lang).c_str(), "-"))
                             apply_shortcut(s, Shortcut::Smaller);
                         if (ImGui::MenuItem(label(Text::KeyLarger, lang).c_str(), "+"))
                             apply_shortcut(s, Shortcut::Larger);
                     }});
    if (s.japanese_font) {
        const std::string lang_button = std::string(to_string(s.view.language)) + " (L)";
        items.push_back({separator + small_button_width(lang_button),
                         [&s, lang_button] {
                             ImGui::Separator();
                             if (ImGui::SmallButton(lang_button.c_str()))
                                 apply_shortcut(s, Shortcut::Language);
                             probe_item("menu language");
                         },
                         [&s, lang_button] {
                             if (ImGui::MenuItem(lang_button.c_str()))
                                 apply_shortcut(s, Shortcut::Language);
                         }});
    }
    float room = ImGui::GetContentRegionAvail().x;
    float all = 0.0f;
    for (const BarItem& b : items) all += b.width;
    std::size_t on_bar = items.size();
    if (all > room) {  // the "»" menu takes its place at the end
        room -= menu_width("\u00bb") + separator;
        on_bar = 0;
        for (float used = 0.0f; on_bar < items.size() && used + items[on_bar].width <= room;
             ++on_bar)
            used += items[on_bar].width;
    }
    for (std::size_t i = 0; i < on_bar; ++i) items[i].on_bar();
    if (on_bar < items.size()) {
        ImGui::Separator();
        if (ImGui::BeginMenu("\u00bb##more")) {
            for (std::size_t i = on_bar; i < items.size(); ++i) items[i].in_menu();
            ImGui::EndMenu();
        }
        probe_item("menu more");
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
    // Presentation mode: the player alone, on the whole window (presentation.cpp).
    const bool present = s.view.present && s.tab == Tab::Player;
    before();
    if (!present) draw_main_menu(s);
    before();
    if (s.tab == Tab::Player)
        draw_player(s);
    else
        draw_local_model_explorer(s);
    before();
    if (s.tab == Tab::Player && s.lesson.lesson && !present) draw_lesson(s);
    before();
    player_ui::draw_bookmark_popups(s, effective_language(s));  // the quit prompt on every tab
    draw_shortcuts_window(s);
}

}  // namespace shadelab::app
