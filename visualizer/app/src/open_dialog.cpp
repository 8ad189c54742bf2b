// File → Open: the dialog (a path field that opens on Return, the project's lessons with their
// titles, then a folder's scenes and traces, starting in the project's lessons/scenes), and
// open_path, which opens what the dialog or a drop names: the path resolved as the command
// line resolves it (formats::resolve_input_path), a lesson as a lesson, else a scene or trace.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "player_ui.h"
#include "shadelab/app/layout_probe.h"
#include "shadelab/formats/project_files.h"

namespace shadelab::app {

namespace fs = std::filesystem;
using namespace player_ui;

bool is_lesson_file(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    const std::size_t start = head.find_first_not_of(" \t\r\n");
    return start != std::string::npos && head[start] == '{' &&
           head.find("\"shadelab_lesson\"") != std::string::npos;
}

bool open_path(AppState& s, const std::string& typed) {
    const std::string file = formats::resolve_input_path(typed);
    if (!is_lesson_file(file)) {
        if (!open_in_player(s, file)) return false;
        if (s.lesson.lesson) {  // another file: the lesson, if any, is closed
            s.lesson = LessonSession{};
            set_concealment(s.player, std::nullopt);
        }
        return true;
    }
    try {
        keep_bookmarks(s.player);
        open_student_lesson(s.lesson, file, s.player);  // says when progress cannot be kept
        s.player.bookmarks = BookmarkList{};            // a lesson's steps are not the file's steps
        s.player.message.clear();
        s.tab = Tab::Player;
        return true;
    } catch (const std::exception& e) {
        s.player.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
        s.tab = Tab::Player;
        return false;
    }
}

namespace player_ui {

namespace {

// The project's lessons, with their titles in `lang`, read when the dialog opens.
std::vector<std::pair<std::string, std::string>> lesson_list(Language lang) {
    std::vector<std::pair<std::string, std::string>> out;
    std::error_code ec;
    const fs::path dir = formats::lessons_folder("lessons");
    if (dir.filename() != "lessons" || !fs::is_directory(dir, ec)) return out;  // none found
    for (const fs::path& f : course::list_lessons(dir)) {
        try {
            const course::Lesson l = course::load_lesson(f, false);
            out.emplace_back(f.string(),
                             l.section + "  " + course::pick(first_language(lang), l.title));
        } catch (const std::exception&) {  // listed by its name; opening it says what is wrong
            out.emplace_back(f.string(), f.filename().string());
        }
    }
    return out;
}

}  // namespace

void draw_open_dialog(AppState& s, Language lang) {
    PlayerUi& ui = s.player;
    bool appearing = false;
    if (ui.open_dialog) {
        ImGui::OpenPopup("###open");
        ui.open_dialog = false;
        appearing = true;
        if (ui.dialog_dir.empty()) ui.dialog_dir = formats::lessons_folder("scenes").string();
        ui.dialog_lessons = lesson_list(lang);
        ui.dialog_message.clear();
    }
    // As wide as its title (within the window), as tall as two lists need.
    const float fs = ImGui::GetFontSize();
    const ImGuiStyle& st = ImGui::GetStyle();
    const ImVec2 view = ImGui::GetMainViewport()->WorkSize;
    std::string title = label(Text::OpenTitle, lang);
    if (ImGui::CalcTextSize(title.c_str()).x > view.x - 4.0f * fs)  // one language then
        title = label(Text::OpenTitle, first_language(lang));
    ImGui::SetNextWindowSize(
        ImVec2(std::min(std::max(40.0f * fs, ImGui::CalcTextSize(title.c_str()).x + 4.0f * fs),
                        view.x - 2.0f * fs),
               std::min(28.0f * fs, view.y - 2.0f * fs)),
        ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal((title + "###open").c_str())) return;
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(ui.dialog_dir.c_str());
    ImGui::PopTextWrapPos();
    if (appearing) ImGui::SetKeyboardFocusHere();  // type a path at once; Return opens it
    const std::string open_text = label(Text::MenuOpen, lang),
                      cancel_text = label(Text::Cancel, lang);
    const float buttons = ImGui::CalcTextSize(open_text.c_str()).x +
                          ImGui::CalcTextSize(cancel_text.c_str()).x + 4.0f * st.FramePadding.x +
                          2.0f * st.ItemSpacing.x;
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - buttons, 8.0f * fs));
    const bool enter =
        ImGui::InputText("###path", ui.path_field.data(), ui.path_field.size(),
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    probe_item("open path");
    ImGui::SameLine();
    bool open = ImGui::Button((open_text + "###openbtn").c_str()) || enter;
    probe_item("open button");
    ImGui::SameLine();
    if (ImGui::Button((cancel_text + "###cancel").c_str())) ImGui::CloseCurrentPopup();
    probe_item("open cancel");
    if (!ui.dialog_message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, kError);
        ImGui::TextWrapped("%s", ui.dialog_message.c_str());
        ImGui::PopStyleColor();
    }
    // The folder's scenes and traces above, the project's lessons below, each scrolling.
    std::string chosen;
    const float lessons_h = ui.dialog_lessons.empty()
                                ? 0.0f
                                : std::floor(0.5f * (ImGui::GetContentRegionAvail().y -
                                                     ImGui::GetTextLineHeightWithSpacing()));
    ImGui::BeginChild("files", ImVec2(0, ui.dialog_lessons.empty() ? 0.0f : lessons_h), true);
    std::error_code ec;
    std::vector<fs::directory_entry> entries;
    for (const auto& e : fs::directory_iterator(ui.dialog_dir, ec)) entries.push_back(e);
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.path() < b.path(); });
    if (ImGui::Selectable("..", false, ImGuiSelectableFlags_DontClosePopups))
        ui.dialog_dir = fs::path(ui.dialog_dir).parent_path().string();
    for (const auto& e : entries) {
        const std::string name = e.path().filename().string();
        std::error_code ec2;
        const bool dir = e.is_directory(ec2);
        const std::string ext = e.path().extension().string();
        if (!dir && ((ext != ".json" && ext != ".sltrace") || name.ends_with(".bookmarks.json")))
            continue;
        if (ImGui::Selectable((dir ? name + "/" : name).c_str(), false,
                              ImGuiSelectableFlags_DontClosePopups)) {
            if (dir)
                ui.dialog_dir = e.path().string();
            else
                chosen = e.path().string();
        }
    }
    ImGui::EndChild();
    if (!ui.dialog_lessons.empty()) {
        ImGui::TextColored(kHeading, "%s", label(Text::OpenLessons, lang).c_str());
        ImGui::BeginChild("lessons", ImVec2(0, 0), true);
        for (std::size_t i = 0; i < ui.dialog_lessons.size(); ++i) {
            const std::string item = ui.dialog_lessons[i].second + "###lesson" + std::to_string(i);
            if (ImGui::Selectable(item.c_str(), false, ImGuiSelectableFlags_DontClosePopups))
                chosen = ui.dialog_lessons[i].first;
        }
        ImGui::EndChild();
    }
    if (!chosen.empty()) {
        std::snprintf(ui.path_field.data(), ui.path_field.size(), "%s", chosen.c_str());
        open = true;
    }
    if (open && ui.path_field[0]) {
        if (open_path(s, ui.path_field.data())) {
            ImGui::CloseCurrentPopup();
        } else {  // the dialog stays, with the reader's words
            ui.dialog_message = ui.message;
            ui.message.clear();
        }
    }
    ImGui::EndPopup();
}

}  // namespace player_ui

}  // namespace shadelab::app
