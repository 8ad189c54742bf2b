// The results' layout from 1024 × 768 up to 4K and font scales 0.6–2.5: the figures fit the
// width, never overlap, and keep a readable size; small or large-text windows scroll as one
// page instead of squeezing the figures.
#include <catch2/catch.hpp>

#include "shadelab/app/app.h"

using namespace shadelab::app;

namespace {
bool overlap(const FigureRect& a, const FigureRect& b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}
}  // namespace

TEST_CASE("At 1024 × 768 and 1.0× the figures share one row under the terms", "[app][layout]") {
    // The results area of a 1024 × 768 window at 22 px text: about 650 × 690 pixels.
    const ResultsLayout r = results_layout(650.0f, 690.0f, 22.0f, 150.0f, 8.0f);
    CHECK_FALSE(r.compact);
    CHECK(r.swatch.y == 0.0f);
    CHECK(r.plot.y == 0.0f);
    CHECK(r.diagram.y == 0.0f);
    CHECK(r.plot.w >= kFigureMinWidth * 22.0f);
    CHECK(r.diagram.w >= kFigureMinWidth * 22.0f);
    CHECK(r.diagram.x + r.diagram.w == Approx(650.0f));
    CHECK(r.figures_h >= kFigureMinHeight * 22.0f);
    CHECK(r.figures_h < 690.0f * 0.5f);  // the terms keep the larger part
}

TEST_CASE("At 1280 × 720 and 1.5× the page scrolls and the figures wrap onto rows",
          "[app][layout]") {
    const float fs = 33.0f;  // 22 px × 1.5
    const ResultsLayout r = results_layout(720.0f, 610.0f, fs, 225.0f, 12.0f);
    CHECK(r.compact);
    CHECK(r.diagram.y > 0.0f);  // the diagram on a row of its own
    CHECK(r.diagram.w == Approx(720.0f));
    CHECK(r.plot.w >= kFigureMinWidth * fs);
    CHECK(r.figures_h == Approx(2.0f * kFigureMinHeight * fs + 12.0f));
}

TEST_CASE("Figures fit and never overlap from 1024 × 768 to 4K at every font scale",
          "[app][layout]") {
    for (float width : {300.0f, 480.0f, 650.0f, 900.0f, 1200.0f, 1600.0f, 2450.0f}) {
        for (float scale : {0.6f, 1.0f, 1.3f, 1.5f, 2.0f, 2.5f}) {
            const float fs = 22.0f * scale;
            const float swatch = 6.8f * fs;  // "L [r] = −0.000" and the paddings
            const ResultsLayout r = results_layout(width, 700.0f, fs, swatch, 0.4f * fs);
            INFO("width " << width << ", font scale " << scale);
            for (const FigureRect& f : {r.swatch, r.plot, r.diagram}) {
                CHECK(f.x >= 0.0f);
                CHECK(f.x + f.w <= width + 0.01f);
                CHECK(f.h >= kFigureMinHeight * fs - 0.01f);
                CHECK(f.y + f.h <= r.figures_h + 0.01f);
            }
            CHECK(r.plot.w >= std::min(kFigureMinWidth * fs, width) - 0.01f);
            CHECK(r.diagram.w >= std::min(kFigureMinWidth * fs, width) - 0.01f);
            CHECK_FALSE(overlap(r.swatch, r.plot));
            CHECK_FALSE(overlap(r.plot, r.diagram));
            CHECK_FALSE(overlap(r.swatch, r.diagram));
        }
    }
}

TEST_CASE("A 4K window at 1.0× is roomy", "[app][layout]") {
    const ResultsLayout r = results_layout(2450.0f, 2000.0f, 22.0f, 150.0f, 8.0f);
    CHECK_FALSE(r.compact);
    CHECK(r.diagram.y == 0.0f);
    CHECK(r.figures_h == Approx(2000.0f * 0.36f));
}
