// What the last frame laid out, kept for tests when asked: each control's rectangle with the
// part of the screen its window showed at that moment, and the canvas labels' rectangles
// with the canvas's. The panels record into it; it costs nothing when it is off.
#pragma once

#include <string>
#include <vector>

namespace shadelab::app {

struct ProbeRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct ProbedControl {
    std::string id;
    ProbeRect rect;          // the control as laid out
    ProbeRect visible;       // the part of its window shown (clip rectangle)
    float need_w = 0;        // > 0: the width its caption needs (a tab shrunk below it is cut)
    bool scrolls_y = false;  // its panel scrolls up and down: it may lie above or below the view
};

struct ProbedLabel {
    std::string text;
    ProbeRect rect;    // the label's box
    ProbeRect canvas;  // the canvas it is drawn on
};

struct LayoutProbe {
    bool enabled = false;
    std::vector<ProbedControl> controls;
    std::vector<ProbedLabel> labels;
    void clear() {
        controls.clear();
        labels.clear();
    }
};

LayoutProbe& layout_probe();  // one per process

// After an ImGui item: records it (when the probe is enabled) with the current clip
// rectangle; `need_w` as above.
void probe_item(const char* id, float need_w = 0.0f);

}  // namespace shadelab::app
