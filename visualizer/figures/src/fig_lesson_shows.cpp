// What a lesson's step shows beside its narration, when it is more than its render: the
// same scene under flat, Gouraud and Phong with their counts, the profile of I_p along a
// pixel row, the Monte Carlo estimate of the rendering equation beside the local model.
#include <algorithm>
#include <cmath>

#include "fig_lesson.h"

namespace shadelab::figures::slides {

double draw_picture(Canvas& c, const StepData& s, const ls::Rendered& r,
                    std::optional<RecordRef> mark, bool numbers, Box b, int row) {
    const double note = 9;
    if (s.show == ls::Show::Comparison && !s.comparison.empty()) {
        const double gap = 8, w = (b.w - 2 * gap) / 3;
        const double th = c.measure("Ag", note).h * 2 + 4;
        double below = b.y;
        for (std::size_t k = 0; k < s.comparison.size(); ++k) {
            const ls::ModeRender& sh = s.comparison[k];
            const Box cell{b.x + double(k) * (w + gap), b.y, w, b.h - th};
            const View v = draw_image(c, sh.image, cell);
            const std::string count =
                numbers
                    ? "\n" +
                          escape(c.tr(
                              std::to_string(sh.stats.lighting_evaluations) + " lightings",
                              "照明計算 " + std::to_string(sh.stats.lighting_evaluations) + " 回"))
                    : std::string();
            const Box t =
                c.text("<b>" + escape(mode_name(sh.mode)) + "</b>" + count, cell.x + w / 2,
                       v.bottom() + 4, {0.5, 0}, note, kInk, Face::Text, w);
            below = std::max(below, t.y + t.h);
        }
        return below;
    }
    if (s.show == ls::Show::PathTrace && s.path_trace.samples > 0) {
        const double gap = 6, th = c.measure("Ag", note).h + 4;
        const double h = (b.h - 3 * th - gap) / 2;  // and the line naming the target
        const Image* images[2] = {&r.image, &s.path_trace.image};
        double below = b.y;
        const std::string names[2] = {
            c.tr("the local model", "局所照明モデル"),
            c.tr(
                "the rendering equation (" + std::to_string(s.path_trace.samples) + " paths/pixel)",
                "レンダリング方程式（画素あたり " + std::to_string(s.path_trace.samples) +
                    " 経路）")};
        for (int k = 0; k < 2; ++k) {
            const Box cell{b.x, below + (k ? gap : 0), b.w, h};
            const View v = draw_image(c, *images[k], cell);
            if (k == 0 && mark) draw_target(c, v, r.trace, *mark, numbers);
            const Box t = c.text(escape(names[k]), cell.x + b.w / 2, v.bottom() + 2, {0.5, 0}, note,
                                 kInk, Face::Text, b.w);
            below = std::max(below, t.y + t.h);
        }
        return below;
    }
    if (s.show == ls::Show::RowProfile && row >= 0 && row < r.image.height) {
        const Box top{b.x, b.y, b.w, b.h * 0.58};
        const View v = draw_image(c, r.image, top);
        const double yr = v.Y(row + 0.5);
        marked_line(c, v.X(0), yr, v.X(r.image.width), yr, okabe_ito::vermillion, 1.2, {5, 3});
        // I_p along the row: the mean of r, g, b of the drawn pixels.
        // Under the image, column for column.
        const Box plot{v.X(0), v.bottom() + 10, v.X(r.image.width) - v.X(0),
                       b.y + b.h - v.bottom() - 30};
        c.line(plot.x, plot.y + plot.h, plot.x + plot.w, plot.y + plot.h, kGrey, 0.8);
        c.line(plot.x, plot.y, plot.x, plot.y + plot.h, kGrey, 0.8);
        c.text("1", plot.x - 4, plot.y, {1, 0.5}, 8, kGrey);
        c.text("0", plot.x - 4, plot.y + plot.h, {1, 0.5}, 8, kGrey);
        std::vector<double> xy;
        for (const ls::RowSample& col : ls::row_profile(r.image, row).columns) {
            if (!col.drawn) continue;
            const glm::vec3 I = col.I_p;
            const double m = std::clamp(double(I.x + I.y + I.z) / 3.0, 0.0, 1.0);
            xy.push_back(v.X(col.x + 0.5));
            xy.push_back(plot.y + plot.h * (1 - m));
        }
        c.polyline(xy, okabe_ito::blue, 1.4);
        c.text(math("I_p") + " " +
                   escape(c.tr("along row y = " + std::to_string(row) + " (mean of r, g, b)",
                               "行 y = " + std::to_string(row) + " に沿って（r, g, b の平均）")),
               plot.x + plot.w, plot.y + plot.h + 3, {1, 0}, 8.5, kGrey);
        return plot.y + plot.h + 14;
    }
    return draw_marked_image(c, r, mark, numbers, b);
}

}  // namespace shadelab::figures::slides
