// The bookmarks in the window (bookmarks.h holds the file and the list): B marks the current
// step and asks its name in a small popup (the step's name by default), ] and [ jump to the
// next and previous bookmark, Ctrl+S (or File → Save bookmarks) writes them beside the opened
// file, and quitting with bookmarks not saved asks once whether to save them.
#include <algorithm>
#include <cstdio>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/step_name_text.h"

namespace shadelab::app {

using namespace player_ui;

void jump_to_bookmark(PlayerUi& ui, int dir) {
    Player& p = *ui.player;
    if (p.empty() || p.step_count() == 0) return;
    const int i = bookmark_beside(ui.bookmarks, p.step_index(), dir);
    if (i < 0) return;
    ui.playing = false;
    const std::string changed = go_to_bookmark(p, ui.bookmarks.marks[std::size_t(i)]);
    if (!changed.empty()) ui.message = changed;
}

bool save_bookmarks(PlayerUi& ui) {
    if (ui.bookmarks.file.empty()) return false;
    if (!ui.bookmarks_persist) {
        ui.message =
            "the page keeps bookmarks until it is reloaded; the desktop app saves them beside "
            "the file (docs/web.md)";
        return false;
    }
    if (!ui.bookmarks.problem.empty()) {
        ui.message = ui.bookmarks.problem + " (the bookmarks were not saved over it)";
        return false;
    }
    try {
        write_bookmarks(ui.bookmarks.file, ui.bookmarks.marks);
        ui.bookmarks.unsaved = false;
        return true;
    } catch (const std::exception& e) {
        ui.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
        return false;
    }
}

void keep_bookmarks(PlayerUi& ui) {
    if (!ui.bookmarks.unsaved || ui.bookmarks.file.empty() || !ui.bookmarks_persist) return;
    if (save_bookmarks(ui))
        std::fprintf(stderr, "shadelab app: bookmarks saved to %s before another file opened\n",
                     ui.bookmarks.file.string().c_str());
}

void open_bookmarks_of(PlayerUi& ui, const std::filesystem::path& opened) {
    try {
        ui.bookmarks = load_bookmarks(opened, *ui.player);
    } catch (const std::exception& e) {  // the file opened; its bookmarks file is left alone
        ui.bookmarks = BookmarkList{};
        ui.bookmarks.file = bookmarks_file_for(opened);
        ui.bookmarks.problem = e.what();
        ui.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
    }
}

bool may_quit(AppState& s) {
    if (!s.quit || !s.player.bookmarks.unsaved || s.quit_asked) return true;
    s.quit = false;  // asked once: the next quit goes
    s.quit_asked = true;
    s.ask_save_bookmarks = true;
    return false;
}

namespace player_ui {

std::string bookmark_heading(const PlayerUi& ui) {
    const int i = bookmark_at(ui.bookmarks, ui.player->step_index());
    return i < 0 ? "" : "\u00bb " + ui.bookmarks.marks[std::size_t(i)].name;
}

void bookmark_menu_items(AppState& s, Language lang) {
    PlayerUi& ui = s.player;
    const bool open = !ui.player->empty() && ui.player->step_count() > 0;
    ImGui::Separator();
    if (ImGui::MenuItem(label(Text::KeyBookmark, lang).c_str(), "B", false, open))
        ui.bookmark_popup = true;
    const std::uint64_t k = ui.player->step_index();
    if (ImGui::MenuItem(label(Text::NextBookmark, lang).c_str(), "]", false,
                        open && bookmark_beside(ui.bookmarks, k, 1) >= 0))
        jump_to_bookmark(ui, 1);
    if (ImGui::MenuItem(label(Text::PreviousBookmark, lang).c_str(), "[", false,
                        open && bookmark_beside(ui.bookmarks, k, -1) >= 0))
        jump_to_bookmark(ui, -1);
    if (ImGui::MenuItem(label(Text::SaveBookmarks, lang).c_str(), "Ctrl+S", false,
                        ui.bookmarks.unsaved && !ui.bookmarks.file.empty()))
        save_bookmarks(ui);
    for (std::size_t i = 0; i < ui.bookmarks.marks.size(); ++i) {
        const Bookmark& b = ui.bookmarks.marks[i];
        const std::string item = "  " + b.name + "###bookmark" + std::to_string(i);
        if (ImGui::MenuItem(item.c_str(), nullptr, b.step == k)) {
            ui.playing = false;
            const std::string changed = go_to_bookmark(*ui.player, b);
            if (!changed.empty()) ui.message = changed;
        }
    }
}

void draw_bookmark_popups(AppState& s, Language lang) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;
    // B: the name, the step's own by default; Return keeps it.
    bool naming = false;
    if (ui.bookmark_popup) {
        ui.bookmark_popup = false;
        if (!p.empty() && p.step_count() > 0 && !ui.bookmarks.file.empty()) {
            const int at = bookmark_at(ui.bookmarks, p.step_index());
            const std::string name = at >= 0 ? ui.bookmarks.marks[std::size_t(at)].name
                                             : to_string(p.current_name(), first_language(lang));
            // A name longer than the field (the file allows 400 bytes) is cut before a
            // character, never inside one: the name is saved as UTF-8.
            std::size_t n = std::min(name.size(), ui.bookmark_name.size() - 1);
            while (n > 0 && n < name.size() && (static_cast<unsigned char>(name[n]) & 0xC0) == 0x80)
                --n;
            name.copy(ui.bookmark_name.data(), n);
            ui.bookmark_name[n] = '\0';
            ImGui::OpenPopup("###bookmark");
            naming = true;
        } else if (!p.empty()) {
            ui.message = label(Text::BookmarksNeedFile, lang);
        }
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal((label(Text::KeyBookmark, lang) + "###bookmark").c_str(), nullptr,
                               flags)) {
        ImGui::TextUnformatted(step_heading(p, first_language(lang)).c_str());
        if (naming) ImGui::SetKeyboardFocusHere();
        ImGui::SetNextItemWidth(24.0f * ImGui::GetFontSize());
        const bool enter = ImGui::InputText(
            "###bookmark_name", ui.bookmark_name.data(), ui.bookmark_name.size(),
            ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        probe_item("bookmark name");
        const bool ok = ImGui::Button((label(Text::Mark, lang) + "###mark").c_str()) || enter;
        ImGui::SameLine();
        if (ImGui::Button((label(Text::Cancel, lang) + "###cancel_mark").c_str()))
            ImGui::CloseCurrentPopup();
        if (ok && ui.bookmark_name[0]) {
            mark_step(ui.bookmarks, p, ui.bookmark_name.data());
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    // Quitting with bookmarks not saved: asked once.
    if (s.ask_save_bookmarks) {
        s.ask_save_bookmarks = false;
        ImGui::OpenPopup("###save_bookmarks");
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    // Closed without an answer (Esc): the next quit asks again, it does not quit unasked.
    if (s.quit_asked && !s.quit && !ImGui::IsPopupOpen("###save_bookmarks")) s.quit_asked = false;
    if (ImGui::BeginPopupModal((label(Text::SaveBookmarks, lang) + "###save_bookmarks").c_str(),
                               nullptr, flags)) {
        ImGui::PushTextWrapPos(
            std::min(30.0f * ImGui::GetFontSize(), ImGui::GetMainViewport()->WorkSize.x * 0.8f));
        ImGui::TextWrapped("%s %s", label(Text::UnsavedBookmarks, lang).c_str(),
                           ui.bookmarks.file.string().c_str());
        ImGui::PopTextWrapPos();
        // The three answers on one row when they fit in the window, else one under another.
        const std::string answers[3] = {label(Text::SaveAndQuit, lang),
                                        label(Text::QuitWithoutSaving, lang),
                                        label(Text::Cancel, lang)};
        const ImGuiStyle& st = ImGui::GetStyle();
        float row = 0.0f;
        for (const std::string& a : answers)
            row += ImGui::CalcTextSize(a.c_str()).x + 2.0f * st.FramePadding.x + st.ItemSpacing.x;
        const bool one_row = row + 2.0f * st.WindowPadding.x <=
                             ImGui::GetMainViewport()->WorkSize.x - 2.0f * ImGui::GetFontSize();
        const auto next = [&] {
            if (one_row) ImGui::SameLine();
        };
        if (ImGui::Button((answers[0] + "###save_quit").c_str())) {
            if (save_bookmarks(ui))
                s.quit = true;
            else
                s.quit_asked = false;  // not saved (the message says why): ask again
            ImGui::CloseCurrentPopup();
        }
        probe_item("save and quit");
        next();
        if (ImGui::Button((answers[1] + "###discard_quit").c_str())) {
            s.quit = true;
            ImGui::CloseCurrentPopup();
        }
        probe_item("quit without saving");
        next();
        if (ImGui::Button((answers[2] + "###cancel_quit").c_str())) {
            s.quit_asked = false;  // the next quit asks again
            ImGui::CloseCurrentPopup();
        }
        probe_item("cancel quit");
        ImGui::EndPopup();
    }
}

}  // namespace player_ui

}  // namespace shadelab::app
