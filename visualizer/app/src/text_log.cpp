// The windows' text as ImGui's log writes it (app.h: AppState::text_log), for tests that read
// what a frame shows: ImGui logs every text a window renders between LogToBuffer and the
// window's End, which ends the log; each window starts its own and hands it over first.
#include <imgui.h>
#include <imgui_internal.h>

#include "shadelab/app/app.h"

namespace shadelab::app {

void start_text_log(const AppState& s) {
    if (s.text_log && !GImGui->LogEnabled) ImGui::LogToBuffer();
}

void collect_text_log(AppState& s) {
    if (!s.text_log || !GImGui->LogEnabled) return;
    *s.text_log += GImGui->LogBuffer.c_str();
    *s.text_log += "\n";
    ImGui::LogFinish();
}

}  // namespace shadelab::app
