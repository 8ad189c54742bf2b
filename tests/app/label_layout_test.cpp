// The canvas labels' placer (label_layout.h) on its own: beside the point when there is room,
// else the nearest free place with a leader; given the image, off it when the canvas has room
// beside it (presentation mode's half-width canvas), and never over another label or point.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "shadelab/app/label_layout.h"

using namespace shadelab::app;

namespace {

bool overlap(const LabelBox& a, const LabelBox& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
bool inside(const LabelBox& b, const LabelBox& area) {
    return b.x0 >= area.x0 && b.y0 >= area.y0 && b.x1 <= area.x1 && b.y1 <= area.y1;
}

}  // namespace

TEST_CASE("Labels: beside their points, or moved with a leader; off the image when it leaves room",
          "[app][labels]") {
    const LabelBox area{0, 0, 500, 700};
    const LabelBox image{0, 200, 500, 500};  // bands of 200 px above and below it
    // One label on a point in the image's middle: beside it (right, above) without the image,
    // 6 px from the point.
    const std::vector<LabelRequest> one = {{250, 350, 200, 30, 0}};
    const auto plain = place_labels(one, area, 6.0f);
    REQUIRE(plain[0].placed);
    CHECK_FALSE(plain[0].leader);
    CHECK(plain[0].box.x0 == 256.0f);
    CHECK(plain[0].box.y1 == 344.0f);
    CHECK(plain[0].covers == 0.0f);  // no image given: nothing counted
    // With the image: ~150 px into a band beats covering 200 px of it; a leader back.
    const auto off = place_labels(one, area, 6.0f, &image);
    REQUIRE(off[0].placed);
    CHECK(off[0].covers == 0.0f);
    CHECK(off[0].leader);
    // Just off the image, at its edge (within the grid's step, 30 / 4), above or below it.
    const bool above = off[0].box.y1 <= image.y0 && off[0].box.y1 >= image.y0 - 8.0f;
    const bool below = off[0].box.y0 >= image.y1 && off[0].box.y0 <= image.y1 + 8.0f;
    INFO("box y " << off[0].box.y0 << " .. " << off[0].box.y1);
    CHECK((above || below));
    // A point near the image's top edge: the box beside it would reach 9 px into the image
    // (costing 200 · 9 / 30 = 60 px); just above the image instead, 15 px from its point.
    const auto near = place_labels({{250, 215, 200, 30, 0}}, area, 6.0f, &image);
    CHECK(near[0].covers == 0.0f);
    CHECK(near[0].box.y1 <= image.y0);
    CHECK(near[0].box.y1 >= image.y0 - 8.0f);  // the grid's step: 30 / 4
    // Seven labels, as a Gouraud pixel step has them: all placed apart, on the area, none on
    // another's point, and the bands used before the image.
    std::vector<LabelRequest> seven;
    for (int i = 0; i < 7; ++i)
        seven.push_back({100.0f + 40.0f * i, 260.0f + 30.0f * i, 260, 36, i % 4});
    const auto places = place_labels(seven, area, 6.0f, &image);
    float covered = 0.0f;
    for (std::size_t i = 0; i < places.size(); ++i) {
        INFO("label " << i);
        CHECK(places[i].placed);
        CHECK(inside(places[i].box, area));
        covered += places[i].covers;
        for (std::size_t j = 0; j < places.size(); ++j) {
            if (j == i) continue;
            CHECK_FALSE(overlap(places[i].box, places[j].box));
            const LabelBox point{seven[j].anchor_x - 4.5f, seven[j].anchor_y - 4.5f,
                                 seven[j].anchor_x + 4.5f, seven[j].anchor_y + 4.5f};
            CHECK_FALSE(overlap(places[i].box, point));
        }
    }
    // The bands are used before the image: less of it covered than by the same labels placed
    // beside their points regardless of it.
    float covered_beside = 0.0f;
    for (const LabelPlace& p : place_labels(seven, area, 6.0f)) {
        const float w = std::min(p.box.x1, image.x1) - std::max(p.box.x0, image.x0);
        const float h = std::min(p.box.y1, image.y1) - std::max(p.box.y0, image.y0);
        if (w > 0 && h > 0) covered_beside += w * h;
    }
    INFO("covered " << covered << " px², beside their points " << covered_beside << " px²");
    CHECK(covered_beside > 7 * 260 * 36 * 0.5f);
    // At most two of the seven stay over it: the bands' other places would put a label over
    // a leader line, or a leader over a label.
    CHECK(covered <= 2 * 260 * 36);
    // No leader line runs through another label (sampled along each line, 1 px inside).
    for (std::size_t i = 0; i < places.size(); ++i) {
        if (!places[i].leader) continue;
        float nx = 0, ny = 0;
        nearest_on_box(places[i].box, seven[i].anchor_x, seven[i].anchor_y, nx, ny);
        for (std::size_t j = 0; j < places.size(); ++j) {
            if (j == i) continue;
            const LabelBox& b = places[j].box;
            bool through = false;
            for (float t = 0.0f; t <= 1.0f; t += 0.002f) {
                const float x = seven[i].anchor_x + t * (nx - seven[i].anchor_x);
                const float y = seven[i].anchor_y + t * (ny - seven[i].anchor_y);
                through |= x > b.x0 + 1 && x < b.x1 - 1 && y > b.y0 + 1 && y < b.y1 - 1;
            }
            INFO("the leader of label " << i << " and label " << j);
            CHECK_FALSE(through);
        }
    }
    // No room at all: the caller is told (placed false) to shrink the text.
    const auto none = place_labels({{10, 10, 600, 30, 0}}, area, 6.0f);
    CHECK_FALSE(none[0].placed);
}
