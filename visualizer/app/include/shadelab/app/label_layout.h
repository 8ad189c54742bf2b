// Where the canvas's labels go, without a window: each label wants a place beside its point
// (the vertex, a, b, P) and may not overlap another label, cover another label's point or
// leave the canvas. A label that cannot sit beside its point moves to the nearest free place
// and gets a leader line back to it. Given the image's place on the canvas, a label keeps off
// the image when there is room beside it: covering the image costs as much as moving that much
// further away. Screen pixels, y down.
#pragma once

#include <vector>

namespace shadelab::app {

struct LabelBox {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct LabelRequest {
    float anchor_x = 0, anchor_y = 0;  // the point it names
    float w = 0, h = 0;                // the label's size
    // The side it prefers: 0 right above, 1 right below, 2 left above, 3 left below.
    int prefer = 0;
};

struct LabelPlace {
    LabelBox box;
    bool leader = false;  // moved away from its point: draw a line back to it
    bool placed = false;  // false: no free place (the caller shrinks the text and tries again)
    float covers = 0;     // the area of the image it covers (square pixels)
};

// Places the labels in order (earlier ones first choose), each at least `gap` from its point.
// `image` (may be null): the image's box; a place costs its distance from the point plus the
// width of image it covers (its covered area over its height), and the cheapest free one wins.
std::vector<LabelPlace> place_labels(const std::vector<LabelRequest>& labels, LabelBox area,
                                     float gap, const LabelBox* image = nullptr);

// The point on `b` nearest to (x, y): where a leader line meets the label.
void nearest_on_box(const LabelBox& b, float x, float y, float& out_x, float& out_y);

}  // namespace shadelab::app
