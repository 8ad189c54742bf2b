// The layout probe (layout_probe.h): the last frame's controls and canvas labels, for tests.
#include "shadelab/app/layout_probe.h"

#include <imgui.h>

namespace shadelab::app {

LayoutProbe& layout_probe() {
    static LayoutProbe probe;
    return probe;
}

void probe_item(const char* id, float need_w) {
    LayoutProbe& p = layout_probe();
    if (!p.enabled) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 c0 = dl->GetClipRectMin(), c1 = dl->GetClipRectMax();
    p.controls.push_back({id,
                          {a.x, a.y, b.x, b.y},
                          {c0.x, c0.y, c1.x, c1.y},
                          need_w,
                          ImGui::GetScrollMaxY() > 0.0f});
}

}  // namespace shadelab::app
