// Figure 10, Gouraud meets Phong (lesson 15, §4.4.2 (4) and §4.4.3): one triangle whose
// highlight falls between its vertices, drawn with Gouraud and with Phong shading; the same
// pixel's I_p under both (the trace's pixel records) and one row's brightness of both modes
// on one plot.
#include <algorithm>
#include <cmath>

#include "figures_internal.h"
#include "shadelab/error.h"

namespace shadelab::figures {

namespace {

struct ModeView {
    std::vector<std::uint8_t> rgb;
    int w = 0, h = 0;
    std::vector<float> row;  // the row's profile (row_profile)
    glm::vec3 I_p{0.0f};     // the pixel's record
};

struct GouraudPhongData {
    std::string name;
    int x = 0, y = 0;  // the pixel P; its row is the plotted one
    ModeView gouraud, phong;
};

// The record of pixel (x, y) in a trace of its row: the last one written there that passed
// the depth test, as the image shows it.
std::optional<glm::vec3> pixel_at(const Trace& t, int x) {
    std::optional<glm::vec3> out;
    for_each_written_pixel(t, [&](int px, int, std::uint32_t i) {
        if (px == x) out = written_colour(t, i);
    });
    return out;
}

void draw_gouraud_phong(Canvas& c, const GouraudPhongData& d) {
    const std::string at = "(" + std::to_string(d.x) + ", " + std::to_string(d.y) + ")";
    const Box box =
        frame(c, "Gouraud meets Phong: a highlight between the vertices",
              "グーローとフォン: 頂点の間のハイライト",
              c.note("scene ", "シーン ") + escape(d.name) + " · " + c.note("pixel ", "画素 ") +
                  at + ", " + c.note("row ", "行 ") + std::to_string(d.y) + " · " +
                  c.note("the numbers and the curves are the trace's pixel records",
                         "数値と曲線はトレースの画素の記録"));
    const bool wide = c.width() / c.height() > 1.5;
    // Labels in Japanese for ja and ja+en (the title and the caption carry the English).
    auto label_of = [&](const std::string& en, const std::string& ja) {
        return c.language() == Language::English ? en : ja;
    };
    const double gap = 14;
    const Box pics =
        wide ? Box{box.x, box.y, box.w * 0.5, box.h} : Box{box.x, box.y, box.w, box.h * 0.5};
    const Box plot = wide ? Box{pics.x + pics.w + gap, box.y, box.w - pics.w - gap, box.h}
                          : Box{box.x, pics.y + pics.h + 8, box.w, box.h - pics.h - 8};
    const double head_size = wide ? 12 : 9, value_size = wide ? 10 : 7.5;
    // The two pictures side by side, P and its row marked, I_p under each.
    struct Panel {
        const ModeView* view;
        const char* en;
        const char* ja;
        Rgb colour;
    };
    const Panel panels[] = {{&d.gouraud, "Gouraud (1971)", "グーロー (1971)", okabe_ito::blue},
                            {&d.phong, "Phong (1975)", "フォン (1975)", okabe_ito::vermillion}};
    const double pw = (pics.w - 8) / 2;
    for (int k = 0; k < 2; ++k) {
        const Panel& p = panels[k];
        const double x = pics.x + k * (pw + 8);
        const Box head = c.text("<b>" + escape(c.tr(p.en, p.ja, true)) + "</b>", x, pics.y, {},
                                head_size, kInk, Face::Text, pw);
        const Box value = c.measure("I", value_size, Face::Math, pw);
        const double top = head.y + head.h + 4;
        const double room = pics.y + pics.h - top - 3 * value.h - 10;
        const double s = std::min(pw / p.view->w, room / p.view->h);
        const Box img{x, top, p.view->w * s, p.view->h * s};
        c.image(p.view->rgb, p.view->w, p.view->h, img.x, img.y, img.w, img.h, true);
        c.rect(img.x, img.y, img.w, img.h, nullptr, &kGrey, 0.5);
        const double ry = img.y + (d.y + 0.5) * s;
        c.line(img.x - 5, ry, img.x, ry, okabe_ito::orange, 1.6);
        c.line(img.x + img.w, ry, img.x + img.w + 5, ry, okabe_ito::orange, 1.6);
        const Rgb ring = okabe_ito::orange;
        c.circle(img.x + (d.x + 0.5) * s, ry, std::max(3.0, s * 1.6), nullptr, &ring, 1.6);
        c.text(label_of(math("I_p") + " at " + math("P") + " " + at + " =",
                        math("P") + " " + at + " での " + math("I_p") + " =") +
                   "\n" + rgb_text(p.view->I_p),
               x, img.y + img.h + 6, {}, value_size, p.colour, Face::Math, pw);
    }
    // The row: both modes' brightness on one plot, P's column marked.
    const double label = wide ? 10 : 8;
    const Box name =
        c.text(escape(label_of("row " + std::to_string(d.y) + ": brightness (mean of r, g, b)",
                               "行 " + std::to_string(d.y) + " の明るさ（r, g, b の平均）")),
               plot.x, plot.y, {}, label, kInk, Face::Text, plot.w);
    const std::string note_text = escape(label_of(
        "Gouraud lights the three vertices only and interpolates between them: the "
        "highlight between the vertices is lost. Phong lights every pixel with its "
        "interpolated normal N_p.",
        "グーローは 3 つの頂点だけを照明して間を補間するので、頂点の間のハイライトは消える。"
        "フォンは補間した法線 N_p で画素ごとに照明する。"));
    const Box note = c.measure(mixed(note_text), label - 0.5, Face::Text, plot.w);
    const double legend_h = label * 1.6;
    const Box area{plot.x + 26, name.y + name.h + 6, plot.w - 30,
                   plot.y + plot.h - (name.y + name.h + 6) - 18 - legend_h - note.h - 6};
    const int width = int(d.phong.row.size());
    auto X = [&](double col) { return area.x + col / width * area.w; };
    auto Y = [&](double v) { return area.y + area.h * (1 - v); };
    for (double v : {0.0, 0.5, 1.0}) {
        c.line(area.x, Y(v), area.x + area.w, Y(v), kLight, 0.6);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", v);
        c.text(buf, area.x - 4, Y(v), {1, 0.5}, label - 1, kGrey);
    }
    c.line(area.x, area.y + area.h, area.x + area.w, area.y + area.h, kInk, 1);
    c.line(area.x, area.y, area.x, area.y + area.h, kInk, 1);
    c.line(X(d.x + 0.5), area.y, X(d.x + 0.5), area.y + area.h, okabe_ito::orange, 0.8, {3, 3});
    c.text("P", X(d.x + 0.5), area.y + area.h + 3, {0.5, 0}, label, okabe_ito::orange, Face::Math);
    c.text(escape(label_of("x (pixel column)", "x（画素の列）")), area.x + area.w,
           area.y + area.h + 3, {1, 0}, label - 1, kInk);
    auto curve = [&](const std::vector<float>& row, Rgb col, std::vector<double> dash) {
        std::vector<double> xy;
        for (std::size_t k = 0; k < row.size(); ++k) {
            if (row[k] < 0) {
                c.polyline(xy, col, 1.8, dash);
                xy.clear();
                continue;
            }
            xy.push_back(X(double(k) + 0.5));
            xy.push_back(Y(std::min(1.0f, row[k])));
        }
        c.polyline(xy, col, 1.8, dash);
    };
    curve(d.gouraud.row, okabe_ito::blue, {5, 2.5});
    curve(d.phong.row, okabe_ito::vermillion, {});
    for (const Panel& p : panels) {
        const float v = d.x < width ? p.view->row[std::size_t(d.x)] : -1.0f;
        if (v >= 0) c.circle(X(d.x + 0.5), Y(std::min(1.0f, v)), 3.5, &p.colour, &kWhite, 1);
    }
    // The legend under the plot, then the note.
    double lx = area.x;
    const double ly = area.y + area.h + 18;
    for (const Panel& p : panels) {
        c.line(lx, ly + legend_h / 2, lx + 22, ly + legend_h / 2, p.colour, 1.8,
               p.view == &d.gouraud ? std::vector<double>{5, 2.5} : std::vector<double>{});
        const Box t = c.text(escape(label_of(p.en, p.ja)), lx + 27, ly + legend_h / 2, {0, 0.5},
                             label - 0.5, kInk);
        lx = t.x + t.w + 16;
    }
    c.text(mixed(note_text), plot.x, ly + legend_h + 4, {}, label - 0.5, kInk, Face::Text, plot.w);
}

}  // namespace

Drawing prepare_gouraud_phong(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<GouraudPhongData>();
    d->name = in.name;
    const Scene& scene = in.scene;
    if (scene.lights.empty())
        throw InputError(ErrorCode::BadReference, in.label,
                         "the scene has no light: there is no highlight to find");
    // P: the selected pixel; else lesson 15's (32, 25) in its own scene, or the brightest pixel
    // of the Phong picture (its highlight) in another.
    RenderOptions phong;
    phong.shading = ShadingMode::Phong;
    const Image plain = render_plain(scene, phong);
    const std::vector<std::uint8_t> rgb = to_rgb(plain);
    int bx = 0, by = 0, best = -1;
    for (int y = 0; y < plain.height; ++y)
        for (int x = 0; x < plain.width; ++x) {
            const std::uint8_t* q = &rgb[(std::size_t(y) * std::size_t(plain.width) + x) * 3];
            const int v = q[0] + q[1] + q[2];
            if (v > best) best = v, bx = x, by = y;
        }
    if (r.scene.empty()) bx = 32, by = 25;
    d->x = r.selection.pixel.value_or(bx);
    d->y = r.selection.scanline.value_or(r.selection.row.value_or(by));
    if (d->x < 0 || d->x >= scene.width || d->y < 0 || d->y >= scene.height)
        throw InputError(ErrorCode::BadReference, in.label,
                         "no pixel (" + std::to_string(d->x) + ", " + std::to_string(d->y) +
                             "): the image is " + std::to_string(scene.width) + "×" +
                             std::to_string(scene.height));
    TraceOptions to;
    to.region_y0 = d->y;
    to.region_y1 = d->y + 1;
    for (ShadingMode m : {ShadingMode::Gouraud, ShadingMode::Phong}) {
        RenderOptions ro;
        ro.shading = m;
        const Traced t = render_traced(scene, ro, to);
        ModeView& v = m == ShadingMode::Gouraud ? d->gouraud : d->phong;
        v.rgb = to_rgb(t.image);
        v.w = t.image.width;
        v.h = t.image.height;
        v.row = row_profile(t.trace, scene.width, nullptr);
        const std::optional<glm::vec3> I_p = pixel_at(t.trace, d->x);
        if (!I_p)
            throw InputError(ErrorCode::BadReference, in.label,
                             "pixel (" + std::to_string(d->x) + ", " + std::to_string(d->y) +
                                 ") shows the background: choose a pixel on a surface (--pixel "
                                 "X --scanline Y)");
        v.I_p = *I_p;
    }
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_gouraud_phong(c, *d); };
    return out;
}

}  // namespace shadelab::figures
