// How the cost grows, as a chart: bench/scaling.sh's CSV drawn with the figures' own canvas.
// Both axes are logarithmic, so a cost proportional to the pixels (or the triangles) is a
// straight line of slope 1 and a fixed cost a flat one; docs/performance.md reads them so.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "canvas.h"
#include "shadelab/error.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/read_file.h"

namespace shadelab::figures {

namespace {

// 100 000 rows (the most read) of ten cells each fit in a few megabytes.
constexpr std::uintmax_t kMaxScalingTableBytes = std::uintmax_t(32) << 20;

const char* const kHeader =
    "sweep,scene,size,triangles,mode,threads,median_ms,peak_rss_mb,trace_bytes_per_pixel,rounds";

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

double positive_number(const std::string& text, const std::string& place, const char* what) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    // A measurement is at most 1e12 (ms, MB, triangles, a side's pixels): the chart takes
    // whole decades of its range, and a side of 1e200 would give it endless ones.
    if (used != text.size() || !std::isfinite(v) || v <= 0 || v > 1e12)
        throw InputError(ErrorCode::ParseError, place,
                         std::string(what) + ": expected a positive number up to 1e12, got \"" +
                             formats::display_text(text) + "\"");
    return v;
}

// "Gouraud, 2 threads", "Phong, traced".
std::string series_label(const Canvas& c, const std::string& mode, const std::string& threads) {
    const std::string m = mode == "flat"      ? c.tr("Flat", "フラット")
                          : mode == "gouraud" ? c.tr("Gouraud", "グーロー")
                                              : c.tr("Phong", "フォン");
    if (threads == "traced") return m + c.tr(", traced", "、トレース付き");
    if (threads == "1") return m + c.tr(", 1 thread", "、1 スレッド");
    return m + c.tr(", " + threads + " threads", "、" + threads + " スレッド");
}

// 13440 as "13 440".
std::string grouped(long long v) {
    std::string digits = std::to_string(v), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i && (digits.size() - i) % 3 == 0) out += ' ';
        out += digits[i];
    }
    return out;
}

// 1, 10, 100 … as "1", "10", "100", "1k", "10k", "1M".
std::string decade_label(double v) {
    const char* suffix[] = {"", "k", "M", "G"};
    int k = 0;
    while (v >= 1000 && k < 3) v /= 1000, ++k;
    std::ostringstream s;
    s << v << suffix[k];
    return s.str();
}

}  // namespace

std::vector<ScalingRow> read_scaling_csv(const std::filesystem::path& file) {
    std::istringstream in(formats::read_whole_file(
        file, file.string(),
        {"scaling table", kMaxScalingTableBytes, "kMaxScalingTableBytes in fig_scaling.cpp"}));
    std::string line;
    if (!std::getline(in, line) || line != kHeader)
        throw InputError(
            ErrorCode::ParseError, file.string() + ":1",
            std::string("not bench/scaling.sh's table: expected the header ") + kHeader);
    std::vector<ScalingRow> rows;
    for (int n = 2; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        const std::string place = file.string() + ":" + std::to_string(n);
        if (rows.size() >= 100000)
            throw InputError(ErrorCode::LimitExceeded, place, "more than 100 000 rows");
        const std::vector<std::string> cell = split(line);
        if (cell.size() != 10)
            throw InputError(
                ErrorCode::ParseError, place,
                "expected 10 comma-separated cells, got " + std::to_string(cell.size()));
        ScalingRow r;
        if (cell[0] != "size" && cell[0] != "triangles")
            throw InputError(ErrorCode::ParseError, place,
                             "sweep: expected \"size\" or \"triangles\", got \"" +
                                 formats::display_text(cell[0]) + "\"");
        r.over_triangles = cell[0] == "triangles";
        r.scene = cell[1];
        const std::size_t x = cell[2].find('x');
        if (x == std::string::npos)
            throw InputError(ErrorCode::ParseError, place,
                             "size: expected WxH, got \"" + formats::display_text(cell[2]) + "\"");
        r.size = cell[2];
        r.pixels = positive_number(cell[2].substr(0, x), place, "width") *
                   positive_number(cell[2].substr(x + 1), place, "height");
        r.triangles = positive_number(cell[3], place, "triangles");
        if (cell[4] != "flat" && cell[4] != "gouraud" && cell[4] != "phong")
            throw InputError(ErrorCode::ParseError, place,
                             "mode: expected flat, gouraud or phong, got \"" +
                                 formats::display_text(cell[4]) + "\"");
        r.mode = cell[4];
        if (cell[5] != "traced") positive_number(cell[5], place, "threads");
        r.threads = cell[5];
        r.median_ms = positive_number(cell[6], place, "median_ms");
        r.peak_rss_mb = positive_number(cell[7], place, "peak_rss_mb");
        rows.push_back(r);
    }
    if (rows.empty())
        throw InputError(ErrorCode::ParseError, file.string(), "the table has no rows");
    return rows;
}

Written plot_scaling(const ScalingPlot& p) {
    const std::vector<ScalingRow> all = read_scaling_csv(p.csv);
    // One series per mode and run, points in increasing x.
    struct Series {
        std::string mode, threads;
        std::vector<std::pair<double, double>> points;  // (pixels or triangles, ms)
    };
    std::vector<Series> series;
    std::string scene, size;
    double triangles_fixed = 0;  // the size sweep's triangles
    for (const ScalingRow& r : all) {
        if (r.over_triangles != (p.over == ScalingAxis::Triangles)) continue;
        scene = r.scene, size = r.size, triangles_fixed = r.triangles;
        auto it = std::find_if(series.begin(), series.end(), [&](const Series& s) {
            return s.mode == r.mode && s.threads == r.threads;
        });
        if (it == series.end()) it = series.insert(series.end(), Series{r.mode, r.threads, {}});
        it->points.emplace_back(r.over_triangles ? r.triangles : r.pixels, r.median_ms);
    }
    if (series.empty())
        throw InputError(ErrorCode::BadReference, p.csv.string(),
                         std::string("the table has no ") +
                             (p.over == ScalingAxis::Triangles ? "triangle" : "size") + " sweep");
    double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
    for (Series& s : series) {
        std::sort(s.points.begin(), s.points.end());
        for (const auto& [x, y] : s.points) {
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
    }
    // Whole decades around the data.
    const double lx0 = std::floor(std::log10(x0)),
                 lx1 = std::max(lx0 + 1, std::ceil(std::log10(x1)));
    const double ly0 = std::floor(std::log10(y0)),
                 ly1 = std::max(ly0 + 1, std::ceil(std::log10(y1)));

    const auto draw = [&](Canvas& c, int) {
        const bool triangles = p.over == ScalingAxis::Triangles;
        std::string where = size;
        if (const std::size_t x = where.find('x'); x != std::string::npos)
            where.replace(x, 1, " × ");
        const std::string sub =
            triangles
                ? c.tr("one UV sphere at " + where + " pixels", "UV 球 1 個、" + where + " 画素")
                : c.tr(scene + ", " + grouped((long long)triangles_fixed) + " triangles",
                       scene + "、三角形 " + grouped((long long)triangles_fixed) + " 個");
        c.text(escape(triangles ? c.tr("Frame time against triangles", "三角形数とフレーム時間")
                                : c.tr("Frame time against image pixels", "画素数とフレーム時間")),
               24, 14, {}, 17);
        c.text(escape(sub + c.tr("; the median of the rounds", "。各ラウンドの中央値")), 24, 38, {},
               11, kGrey);
        const double left = 78, top = 78, right = c.width() - 190, bottom = c.height() - 56;
        auto px = [&](double x) {
            return left + (std::log10(x) - lx0) / (lx1 - lx0) * (right - left);
        };
        auto py = [&](double y) {
            return bottom - (std::log10(y) - ly0) / (ly1 - ly0) * (bottom - top);
        };
        // Grid: decades solid, 2 and 5 between them faint.
        for (double d = lx0; d <= lx1; ++d) {
            for (double m : {1.0, 2.0, 5.0}) {
                const double x = m * std::pow(10.0, d);
                if (std::log10(x) > lx1 + 1e-9) break;
                c.line(px(x), top, px(x), bottom, kLight, m == 1 ? 0.9 : 0.4);
            }
            c.text(escape(decade_label(std::pow(10.0, d))), px(std::pow(10.0, d)), bottom + 6,
                   {0.5, 0}, 11, kInk);
        }
        for (double d = ly0; d <= ly1; ++d) {
            for (double m : {1.0, 2.0, 5.0}) {
                const double y = m * std::pow(10.0, d);
                if (std::log10(y) > ly1 + 1e-9) break;
                c.line(left, py(y), right, py(y), kLight, m == 1 ? 0.9 : 0.4);
            }
            std::ostringstream t;
            t << std::pow(10.0, d);
            c.text(escape(t.str()), left - 6, py(std::pow(10.0, d)), {1, 0.5}, 11, kInk);
        }
        c.rect(left, top, right - left, bottom - top, nullptr, &kGrey, 0.8);
        c.text(escape(triangles ? c.tr("triangles (log)", "三角形数（対数）")
                                : c.tr("pixels (log)", "画素数（対数）")),
               (left + right) / 2, bottom + 24, {0.5, 0}, 12);
        c.text(escape(c.tr("ms per frame (log)", "フレーム時間 ms（対数）")), 24, top - 14, {0, 1},
               11, kGrey);
        // Modes by colour and marker, runs by dash.
        const std::map<std::string, Rgb> colour = {
            {"flat", okabe_ito::blue}, {"gouraud", okabe_ito::orange}, {"phong", okabe_ito::green}};
        auto dash_of = [](const std::string& threads) -> std::vector<double> {
            if (threads == "1") return {};
            if (threads == "traced") return {1.5, 3};
            return {7, 4};
        };
        double legend_y = top + 4;
        for (const Series& s : series) {
            const Rgb col = colour.at(s.mode);
            std::vector<double> xy;
            for (const auto& [x, y] : s.points) xy.insert(xy.end(), {px(x), py(y)});
            c.polyline(xy, col, 1.8, dash_of(s.threads));
            for (const auto& [x, y] : s.points)
                if (s.threads == "traced")
                    c.rect(px(x) - 2.6, py(y) - 2.6, 5.2, 5.2, &kWhite, &col, 1.2);
                else
                    c.circle(px(x), py(y), 2.6, s.threads == "1" ? &col : &kWhite, &col, 1.2);
            c.line(right + 16, legend_y + 6, right + 46, legend_y + 6, col, 1.8,
                   dash_of(s.threads));
            c.text(escape(series_label(c, s.mode, s.threads)), right + 52, legend_y + 6, {0, 0.5},
                   10.5);
            legend_y += 19;
        }
    };
    Written w;
    for (const TextItem& t :
         write_pages(p.out, p.format, p.size, p.dpi, p.font, p.language, 1, draw))
        w.texts.push_back(t.text);
    w.files.push_back(p.out);
    return w;
}

}  // namespace shadelab::figures
