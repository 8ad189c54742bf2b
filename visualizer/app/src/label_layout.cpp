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
// Whether the segment (x0, y0)–(x1, y1) passes through the inside of `b` (Liang–Barsky),
// its ends' own 1 px excepted: a leader line that would cross another label.
bool crosses(const LabelBox& b, float x0, float y0, float x1, float y1) {
    const LabelBox in{b.x0 + 1.0f, b.y0 + 1.0f, b.x1 - 1.0f, b.y1 - 1.0f};
    if (in.x0 >= in.x1 || in.y0 >= in.y1) return false;
    float t0 = 0.0f, t1 = 1.0f;
    const float dx = x1 - x0, dy = y1 - y0;
    const float p[4] = {-dx, dx, -dy, dy};
    const float q[4] = {x0 - in.x0, in.x1 - x0, y0 - in.y0, in.y1 - y0};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0.0f) {
            if (q[k] < 0.0f) return false;
            continue;
        }
        const float t = q[k] / p[k];
        if (p[k] < 0.0f)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    return true;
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
    struct Leader {
        float x0, y0, x1, y1;
    };
    std::vector<Leader> leaders;  // of the labels placed so far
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
        // Covering the image costs its width covered, as if the label were that much further;
        // a leader line crossing a label (the box over an earlier leader, or its own leader
        // over an earlier label) costs four of its heights each.
        const auto extra_cost = [&](const LabelBox& b, bool leader) {
            float cost = covered(b, image) / l.h;
            for (const Leader& e : leaders)
                if (crosses(b, e.x0, e.y0, e.x1, e.y1)) cost += 4.0f * l.h;
            if (leader) {
                float nx = 0, ny = 0;
                nearest_on_box(b, ax, ay, nx, ny);
                for (const LabelBox& t : taken)
                    if (crosses(t, ax, ay, nx, ny)) cost += 4.0f * l.h;
            }
            return cost;
        };
        bool done = false;
        float best = std::numeric_limits<float>::max();
        for (int k = 0; k < 4; ++k) {
            const LabelBox& b = beside[(l.prefer + k) % 4];
            if (!free(b)) continue;
            const float cost = extra_cost(b, false);
            if (cost >= best) continue;
            best = cost;
            out[i] = {b, false, true, covered(b, image)};
            done = true;
            if (cost == 0.0f) break;  // the preferred side that costs nothing
        }
        // Else (or when that is cheaper) the free place nearest the point, on a grid a fraction
        // of the label's size, clear of its own point too.
        if (!done || best > 0.0f) {
            const LabelBox own = points[i];
            const float step_x = std::max(l.w / 8.0f, 4.0f), step_y = std::max(l.h / 4.0f, 3.0f);
            for (float y = area.y0; y + l.h <= area.y1; y += step_y)
                for (float x = area.x0; x + l.w <= area.x1; x += step_x) {
                    const LabelBox b = box_at(x, y);
                    const float d = distance_to(b, ax, ay);
                    if (d >= best || overlap(b, own) || !free(b)) continue;
                    const bool leader = d > 1.5f * gap;
                    const float cost = d + extra_cost(b, leader);
                    if (cost >= best) continue;
                    best = cost;
                    out[i] = {b, leader, true, covered(b, image)};
                    done = true;
                }
        }
        if (!done) out[i] = {beside[l.prefer % 4], false, false, 0.0f};
        taken.push_back(out[i].box);
        if (out[i].leader) {
            float nx = 0, ny = 0;
            nearest_on_box(out[i].box, ax, ay, nx, ny);
            leaders.push_back({ax, ay, nx, ny});
        }
    }
    return out;
}

}  // namespace shadelab::app
