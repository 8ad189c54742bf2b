// The canvas labels' places (label_layout.h): the four places beside the point first, then
// the free place nearest to it on a grid over the canvas; with the image given, the cheapest
// of them all, covering the image counted as distance.
#include "shadelab/app/label_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shadelab::app {

namespace {

bool overlap(const LabelBox& a, const LabelBox& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
bool inside(const LabelBox& b, const LabelBox& area) {
    return b.x0 >= area.x0 && b.y0 >= area.y0 && b.x1 <= area.x1 && b.y1 <= area.y1;
}
float covered(const LabelBox& b, const LabelBox* image) {
    if (!image) return 0.0f;
    const float w = std::min(b.x1, image->x1) - std::max(b.x0, image->x0);
    const float h = std::min(b.y1, image->y1) - std::max(b.y0, image->y0);
    return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}
float distance_to(const LabelBox& b, float x, float y) {
    float nx = 0, ny = 0;
    nearest_on_box(b, x, y, nx, ny);
    return std::hypot(nx - x, ny - y);
}

}  // namespace

void nearest_on_box(const LabelBox& b, float x, float y, float& out_x, float& out_y) {
    out_x = std::clamp(x, b.x0, b.x1);
    out_y = std::clamp(y, b.y0, b.y1);
}

std::vector<LabelPlace> place_labels(const std::vector<LabelRequest>& labels, LabelBox area,
                                     float gap, const LabelBox* image) {
    std::vector<LabelPlace> out(labels.size());
    std::vector<LabelBox> taken;
    // Every point a label names, kept clear of the other labels (a small square about it).
    std::vector<LabelBox> points;
    const float r = std::max(gap * 0.75f, 3.0f);
    for (const LabelRequest& l : labels)
        points.push_back({l.anchor_x - r, l.anchor_y - r, l.anchor_x + r, l.anchor_y + r});
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const LabelRequest& l = labels[i];
        const auto box_at = [&](float x, float y) { return LabelBox{x, y, x + l.w, y + l.h}; };
        const auto free = [&](const LabelBox& b) {
            if (!inside(b, area)) return false;
            for (const LabelBox& t : taken)
                if (overlap(b, t)) return false;
            for (std::size_t j = 0; j < points.size(); ++j)
                if (j != i && overlap(b, points[j])) return false;
            return true;
        };
        // Beside the point: the preferred side first, then the other three.
        const float ax = l.anchor_x, ay = l.anchor_y;
        const LabelBox beside[4] = {box_at(ax + gap, ay - gap - l.h), box_at(ax + gap, ay + gap),
                                    box_at(ax - gap - l.w, ay - gap - l.h),
                                    box_at(ax - gap - l.w, ay + gap)};
        // Covering the image costs its width covered, as if the label were that much further.
        const auto image_cost = [&](const LabelBox& b) { return covered(b, image) / l.h; };
        bool done = false;
        float best = std::numeric_limits<float>::max();
        for (int k = 0; k < 4; ++k) {
            const LabelBox& b = beside[(l.prefer + k) % 4];
            const float cost = image_cost(b);
            if (cost >= best || !free(b)) continue;
            best = cost;
            out[i] = {b, false, true, covered(b, image)};
            done = true;
            if (cost == 0.0f) break;  // the preferred side that covers nothing
        }
        // Else (or, with the image, when that is cheaper) the free place nearest the point, on
        // a grid a fraction of the label's size, clear of its own point too.
        if (!done || best > 0.0f) {
            const LabelBox own = points[i];
            const float step_x = std::max(l.w / 8.0f, 4.0f), step_y = std::max(l.h / 4.0f, 3.0f);
            for (float y = area.y0; y + l.h <= area.y1; y += step_y)
                for (float x = area.x0; x + l.w <= area.x1; x += step_x) {
                    const LabelBox b = box_at(x, y);
                    const float d = distance_to(b, ax, ay);
                    if (d >= best) continue;
                    const float cost = d + image_cost(b);
                    if (cost >= best || overlap(b, own) || !free(b)) continue;
                    best = cost;
                    out[i] = {b, d > 1.5f * gap, true, covered(b, image)};
                    done = true;
                }
        }
        if (!done) out[i] = {beside[l.prefer % 4], false, false, 0.0f};
        taken.push_back(out[i].box);
    }
    return out;
}

}  // namespace shadelab::app
