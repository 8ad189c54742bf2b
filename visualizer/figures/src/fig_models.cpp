// Figures 3, 4 and 9: the local model's geometry (Lambert's N, L, θ; Phong's N, L, R, V, α)
// with cos^n α against α; K_t against β; and the rendering equation beside the local model.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "figures_internal.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"
#include "shadelab/lighting.h"

namespace shadelab::figures {

namespace {

constexpr double kDeg = M_PI / 180.0;

// A plot's axes in a box; maps data to the page.
struct Plot {
    Box area;  // the data area
    double x0, x1, y0, y1;
    double X(double x) const { return area.x + (x - x0) / (x1 - x0) * area.w; }
    double Y(double y) const { return area.y + area.h - (y - y0) / (y1 - y0) * area.h; }
};

Plot axes(Canvas& c, Box box, double x0, double x1, double y0, double y1,
          const std::vector<double>& xticks, const std::vector<double>& yticks,
          const std::string& xlabel, const std::string& ylabel, const std::string& xunit = "") {
    Plot p{{box.x + 34, box.y + 8, box.w - 44, box.h - 44}, x0, x1, y0, y1};
    for (double v : yticks) {
        c.line(p.area.x, p.Y(v), p.area.x + p.area.w, p.Y(v), kLight, 0.6);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", v);
        c.text(buf, p.area.x - 4, p.Y(v), {1, 0.5}, 9, kGrey);
    }
    for (double v : xticks) {
        c.line(p.X(v), p.area.y, p.X(v), p.area.y + p.area.h, kLight, 0.6);
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", v);
        c.text(std::string(buf) + xunit, p.X(v), p.area.y + p.area.h + 3, {0.5, 0}, 9, kGrey);
    }
    c.line(p.area.x, p.area.y + p.area.h, p.area.x + p.area.w, p.area.y + p.area.h, kInk, 1);
    c.line(p.area.x, p.area.y, p.area.x, p.area.y + p.area.h, kInk, 1);
    c.text(xlabel, p.area.x + p.area.w, p.area.y + p.area.h + 16, {1, 0}, 11, kInk, Face::Math);
    c.text(ylabel, p.area.x + 4, p.area.y - 2, {0, 1}, 11, kInk, Face::Math);
    return p;
}

// Curves told apart without colour too: each its own dash pattern.
const std::vector<double> kDashes[] = {{}, {6, 3}, {2, 2.5}, {8, 3, 2, 3}, {1.5, 4}, {12, 4}};
const Rgb kCurveColours[] = {okabe_ito::blue,   okabe_ito::vermillion, okabe_ito::green,
                             okabe_ito::purple, okabe_ito::orange,     okabe_ito::sky_blue};

// A legend of curves: a line sample in each curve's colour and dash, and its label, in a box
// whose top-right corner is (x, y).
void legend(Canvas& c, double x, double y, const std::vector<std::string>& labels,
            const std::vector<bool>& bold) {
    double w = 0;
    for (const std::string& l : labels) w = std::max(w, c.measure(l, 9.5, Face::Math).w);
    const double row = 13, pad = 5, sample = 26;
    const double bw = pad * 3 + sample + w, bh = pad * 2 + row * double(labels.size());
    c.rect(x - bw, y, bw, bh, &kWhite, &kLight, 0.6, 0.92);
    for (std::size_t k = 0; k < labels.size(); ++k) {
        const double ly = y + pad + row * (double(k) + 0.5);
        c.line(x - bw + pad, ly, x - bw + pad + sample, ly, kCurveColours[k % 6],
               bold[k] ? 2.6 : 1.5, kDashes[k % 6]);
        c.text(labels[k], x - bw + 2 * pad + sample, ly, {0, 0.5}, 9.5, kCurveColours[k % 6],
               Face::Math);
    }
}

// --- figure 3 --------------------------------------------------------------------------------

struct ReflectionData {
    SceneInput in;
    Trace trace;
    std::uint32_t lighting = 0, material = 0;
    int x = 0, y = 0;
    float n = 10;
};

// A vector drawn from the origin of a panel at angle `a` from the normal (clockwise positive,
// the normal pointing up), `len` long, with its label.
void ray(Canvas& c, double ox, double oy, double a, double len, Rgb col, const std::string& label,
         double w = 2.2) {
    const double x = ox + std::sin(a) * len, y = oy - std::cos(a) * len;
    c.arrow(ox, oy, x, y, col, w, 10);
    c.text(math(label), ox + std::sin(a) * (len + 12), oy - std::cos(a) * (len + 12), {0.5, 0.5},
           14, col, Face::Math, 0, true);
}

void angle_mark(Canvas& c, double ox, double oy, double a0, double a1, double r, Rgb col,
                const std::string& label) {
    // Cairo angles: 0 along +x, clockwise with y down; ours: 0 up, clockwise.
    c.arc(ox, oy, r, a0 - M_PI / 2, a1 - M_PI / 2, col, 1.2);
    const double mid = (a0 + a1) / 2;
    c.text(math(label), ox + std::sin(mid) * (r + 10), oy - std::cos(mid) * (r + 10), {0.5, 0.5},
           12, col, Face::Math);
}

void surface(Canvas& c, double ox, double oy, double half) {
    const Rgb fill{0.90, 0.90, 0.91};
    c.rect(ox - half, oy, 2 * half, 12, &fill, nullptr);
    c.line(ox - half, oy, ox + half, oy, kInk, 1.6);
}

void draw_reflection(Canvas& c, const ReflectionData& d) {
    const Trace& t = d.trace;
    const LightingRecord& lr = t.lightings[d.lighting];
    const LightTermRecord& lt = t.light_terms[first_light_term(t, d.lighting)];
    const double theta = std::acos(std::clamp(double(lt.cos_theta), -1.0, 1.0));
    const double alpha = std::acos(std::clamp(double(lt.cos_alpha), -1.0, 1.0));
    const double nv = std::acos(std::clamp(double(glm::dot(lr.N, lr.V)), -1.0, 1.0));
    const std::string caption =
        c.note("scene ", "シーン ") + escape(d.in.name) + " · " + c.note("pixel ", "画素 ") + "(" +
        std::to_string(d.x) + ", " + std::to_string(d.y) + ")" +
        c.note(", Phong shading, light 1", ", フォンシェーディング, 光源 1") + " · " +
        c.note("angles as recorded; V turned into the plane of N and L",
               "角度は記録どおり; V は N と L の平面に回して描く");
    const Box box = frame(c, "The local model: Lambert's diffuse and Phong's specular reflection",
                          "局所照明モデル: ランバートの拡散反射とフォンの鏡面反射", caption);
    const bool wide = c.width() / c.height() > 1.5;
    const double pw = wide ? box.w / 3 : box.w / 2;
    // A column stacks the two diagrams (with their formulas under them) over the plot.
    const double ph = wide ? box.h : box.h * 0.33;
    const double plot_top = wide ? box.y : box.y + box.h * 0.45;
    const double title_size = wide ? 12 : 8.5;
    DerivationOptions o;
    o.language = first_language(c.language());
    const std::vector<DerivationLine> lines = derive_lighting_lines(t, d.lighting, d.material, o);
    auto formula_rows = [&](std::initializer_list<Formula> which, double x, double y, double w) {
        for (const DerivationLine& l : lines) {
            if (!l.formula || std::find(which.begin(), which.end(), *l.formula) == which.end())
                continue;
            const Box b = c.text(math(l.text), x, y, {}, wide ? 9.5 : 7, kInk, Face::Math, w);
            y += b.h + 1;
        }
    };

    // Lambert: N up, L at θ.
    {
        const double ox = box.x + pw / 2, oy = box.y + ph * (wide ? 0.62 : 0.9);
        const double len = std::min(pw, ph) * (wide ? 0.36 : 0.5);
        c.text("<b>" + escape(c.tr("Diffuse (Lambert)", "拡散反射（ランバート）", true)) + "</b>",
               box.x, box.y + 2, {}, title_size, kInk, Face::Text, pw - 8);
        surface(c, ox, oy, pw * 0.42);
        ray(c, ox, oy, 0, len, kInk, "N");
        ray(c, ox, oy, -theta, len, okabe_ito::orange, "L");
        angle_mark(c, ox, oy, -theta, 0, len * 0.4, okabe_ito::orange, "θ");
        formula_rows({Formula::CosTheta, Formula::L_d}, box.x + 4, oy + (wide ? 18 : 6), pw - 8);
    }
    // Phong: N up, L at −θ, R at +θ, V at α from R.
    {
        const double px = wide ? box.x + pw : box.x + pw;
        const double ox = px + pw / 2, oy = box.y + ph * (wide ? 0.62 : 0.9);
        const double len = std::min(pw, ph) * (wide ? 0.36 : 0.5);
        c.text("<b>" + escape(c.tr("Specular (Phong)", "鏡面反射（フォン）", true)) + "</b>", px,
               box.y + 2, {}, title_size, kInk, Face::Text, pw - 8);
        surface(c, ox, oy, pw * 0.42);
        // V on the side of R that matches its recorded angle to N.
        const double v_angle = std::abs(theta - alpha - nv) < std::abs(theta + alpha - nv)
                                   ? theta - alpha
                                   : theta + alpha;
        ray(c, ox, oy, 0, len, kInk, "N");
        ray(c, ox, oy, -theta, len, okabe_ito::orange, "L");
        ray(c, ox, oy, theta, len, okabe_ito::blue, "R");
        ray(c, ox, oy, v_angle, len * 0.7, okabe_ito::green, "V");
        angle_mark(c, ox, oy, -theta, 0, len * 0.35, okabe_ito::orange, "θ");
        angle_mark(c, ox, oy, 0, theta, len * 0.35, okabe_ito::blue, "θ");
        angle_mark(c, ox, oy, std::min(theta, v_angle), std::max(theta, v_angle), len * 0.62,
                   okabe_ito::green, "α");
        formula_rows({Formula::Reflection, Formula::CosAlpha, Formula::CosNAlpha, Formula::L_r},
                     px + 4, oy + (wide ? 18 : 6), pw - 8);
    }
    // cos^n α against α.
    {
        const double below_title = c.language() == Language::JapaneseEnglish ? 48 : 34;
        const Box pb =
            wide ? Box{box.x + 2 * pw + 8, box.y + below_title, pw - 8, box.h * 0.74}
                 : Box{box.x + 8, plot_top + 32, box.w * 0.62, box.y + box.h - plot_top - 32};
        c.text("<b>" + mixed(c.tr("cos^n α against α", "α に対する cos^n α", true)) + "</b>", pb.x,
               plot_top + 2, {}, title_size, kInk, Face::Text, pb.w);
        const Plot p =
            axes(c, pb, 0, 90, 0, 1, {0, 30, 60, 90}, {0, 0.5, 1}, math("α"), math("cos^n α"), "°");
        std::vector<float> ns = {1, 2, 5, 10, 50};
        if (std::find(ns.begin(), ns.end(), d.n) == ns.end()) ns.push_back(d.n);
        std::sort(ns.begin(), ns.end());
        for (std::size_t k = 0; k < ns.size(); ++k) {
            std::vector<double> xy;
            for (int i = 0; i <= 180; ++i) {
                const double a = 90.0 * i / 180;
                xy.push_back(p.X(a));
                xy.push_back(p.Y(specular_power(float(std::cos(a * kDeg)), ns[k])));
            }
            const bool own = ns[k] == d.n;
            c.polyline(xy, kCurveColours[k % 6], own ? 2.6 : 1.5, kDashes[k % 6]);
        }
        std::vector<std::string> names;
        std::vector<bool> own;
        {
            for (float n : ns) {
                names.push_back(math("n = " + format_exponent(n)) + (n == d.n ? " ★" : ""));
                own.push_back(n == d.n);
            }
        }
        // The recorded point on the material's curve.
        const double a_rec = std::min(90.0, alpha / kDeg);
        c.circle(p.X(a_rec), p.Y(lt.cos_n_alpha), 4, &okabe_ito::black, &kWhite, 1);
        // The notes: under the plot on a slide, right of it (under the legend) in a column.
        const double note_x = wide ? p.area.x : pb.x + pb.w + 8;
        const double note_y = wide ? p.area.y + p.area.h + 30 : plot_top + 2;
        const double note_w =
            wide ? std::min(p.area.w + 40, c.width() - 6 - p.area.x) : box.x + box.w - note_x;
        const Box note = c.text(escape(c.tr("small n: broad highlight,  large n: sharp",
                                            "n が小さい: 広いハイライト,  大きい: 鋭い", true)),
                                note_x, note_y, {}, wide ? 9.5 : 7.5, kInk, Face::Text, note_w);
        c.text("● " + c.tr("this pixel", "この画素") + " (n = " + format_exponent(d.n) + ", " +
                   math("cos^n α") + " = " + format_number(lt.cos_n_alpha, 3) + ")",
               note_x, note.y + note.h + 2, {0, 0}, wide ? 9 : 7.5, kInk, Face::Text, note_w, true);
        // The legend: on a slide inside the plot's upper right; in a column right of the plot,
        // under the notes.
        if (wide)
            legend(c, p.area.x + p.area.w - 2, p.area.y + 22, names, own);
        else
            legend(c, box.x + box.w, note.y + note.h + 18, names, own);
    }
}

}  // namespace

Drawing prepare_reflection(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<ReflectionData>();
    d->in = in;
    const Scene& scene = in.scene;
    if (scene.lights.empty())
        throw InputError(ErrorCode::BadReference, in.label,
                         "the scene has no light: the reflection figure needs one");
    d->x = r.selection.pixel.value_or(scene.width / 2);
    d->y = r.selection.scanline.value_or(scene.height / 2);
    if (d->x < 0 || d->x >= scene.width || d->y < 0 || d->y >= scene.height)
        throw InputError(ErrorCode::BadReference, in.label,
                         "no pixel (" + std::to_string(d->x) + ", " + std::to_string(d->y) +
                             "): the image is " + std::to_string(scene.width) + "×" +
                             std::to_string(scene.height));
    RenderOptions ro;
    ro.shading = ShadingMode::Phong;
    TraceOptions to;
    to.region_x0 = d->x, to.region_x1 = d->x + 1, to.region_y0 = d->y, to.region_y1 = d->y + 1;
    Traced traced = render_traced(scene, ro, to);
    d->trace = std::move(traced.trace);
    const Trace& t = d->trace;
    std::optional<std::uint32_t> lit;
    for (std::uint32_t k = 0; k < t.pixels.size(); ++k)
        if ((t.pixels[k].flags & PixelDepthPass) && (t.pixels[k].flags & PixelLit)) lit = k;
    if (!lit)
        throw InputError(ErrorCode::BadReference, in.label,
                         "pixel (" + std::to_string(d->x) + ", " + std::to_string(d->y) +
                             ") shows the background: choose a pixel on a surface (--pixel X "
                             "--scanline Y)");
    const PixelPlace at = locate_pixel(t, *lit);
    d->lighting = at.lighting;
    const TriangleRecord& tri = t.triangles[t.scanlines[at.scanline].triangle];
    for (const ObjectRecord& o : t.objects)
        if (o.object == tri.object) d->material = o.material;
    d->n = t.materials[d->material].n;
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_reflection(c, *d); };
    return out;
}

// --- figure 4 --------------------------------------------------------------------------------

namespace {

struct TransparencyData {
    std::string source;  // what K_0, K_1, p came from
    float K_0 = 0.9f, K_1 = 0.2f, p = 2.0f;
};

void draw_transparency(Canvas& c, const TransparencyData& d) {
    const Box box = frame(c, "Transparency: K_t against the angle of incidence β",
                          "透過: 入射角 β に対する K_t", d.source);
    const bool wide = c.width() / c.height() > 1.5;
    const Box pb = wide ? Box{box.x, box.y + 4, box.w * 0.56, box.h - 4}
                        : Box{box.x, box.y + 4, box.w, box.h * 0.58};
    const Plot p = axes(c, pb, 0, 90, 0, 1, {0, 15, 30, 45, 60, 75, 90}, {0, 0.25, 0.5, 0.75, 1},
                        math("β"), math("K_t"), "°");
    std::vector<float> ps = {0.5f, 1, 2, 4, 8};
    if (std::find(ps.begin(), ps.end(), d.p) == ps.end()) ps.push_back(d.p);
    std::sort(ps.begin(), ps.end());
    for (std::size_t k = 0; k < ps.size(); ++k) {
        std::vector<double> xy;
        for (int i = 0; i <= 180; ++i) {
            const double b = 90.0 * i / 180;
            xy.push_back(p.X(b));
            xy.push_back(p.Y(transmission_K_t(d.K_0, d.K_1, ps[k], float(std::cos(b * kDeg)))));
        }
        c.polyline(xy, kCurveColours[k % 6], ps[k] == d.p ? 2.6 : 1.5, kDashes[k % 6]);
    }
    {
        std::vector<std::string> names;
        std::vector<bool> own;
        for (float q : ps) {
            names.push_back(math("p = " + format_exponent(q)) + (q == d.p ? " ★" : ""));
            own.push_back(q == d.p);
        }
        legend(c, p.X(42), p.Y(0.5), names, own);
    }
    // K_0 at β = 0 and K_1 at β = 90°.
    c.line(p.area.x, p.Y(d.K_0), p.area.x + p.area.w, p.Y(d.K_0), kGrey, 0.8, {3, 3});
    c.line(p.area.x, p.Y(d.K_1), p.area.x + p.area.w, p.Y(d.K_1), kGrey, 0.8, {3, 3});
    c.circle(p.X(0), p.Y(d.K_0), 4, &okabe_ito::black, &kWhite);
    c.circle(p.X(90), p.Y(d.K_1), 4, &okabe_ito::black, &kWhite);
    c.text(math("K_0 = " + format_number(d.K_0, 2)) + "  (β = 0°)", p.X(2) + 4, p.Y(d.K_0) - 2,
           {0, 1}, 10, kInk, Face::Math, 0, true);
    c.text(math("K_1 = " + format_number(d.K_1, 2)) + "  (β = 90°)", p.X(88), p.Y(d.K_1) - 3,
           {1, 1}, 10, kInk, Face::Math, 0, true);

    // The formula and the slide's question.
    const Box q = wide ? Box{box.x + pb.w + 14, box.y + 6, box.w - pb.w - 14, box.h}
                       : Box{box.x, box.y + pb.h + 10, box.w, box.h - pb.h - 10};
    double y = q.y;
    y += c.text(math(formula_text(Formula::K_t)), q.x, y, {}, 12, okabe_ito::blue, Face::Math, q.w)
             .h +
         2;
    y += c.text(math(formula_text(Formula::L_t)), q.x, y, {}, 12, okabe_ito::blue, Face::Math, q.w)
             .h +
         8;
    y += c.text(mixed(c.tr("K_t weighs the background L_b: K_t = 1 shows only what lies behind, "
                           "K_t = 0 only the surface itself (L_p′).",
                           "K_t は背景 L_b の重み: K_t = 1 なら後ろのものだけ、K_t = 0 なら面自身 "
                           "(L_p′) だけが見える。")),
                q.x, y, {}, 10, kInk, Face::Text, q.w)
             .h +
         10;
    const Rgb pale{1.0, 0.96, 0.88};
    const std::string question =
        "<b>" + escape(c.tr("The slide's labelling: a question", "スライドの表記についての問い")) +
        "</b>\n" +
        mixed(c.tr("The slide calls K_t = 1 \"opaque\", K_0 \"close to opaque\" and K_1 \"close "
                   "to transparent\". With the formula as written, which end is clear and which "
                   "is opaque? Does a larger p make the surface look more transparent?",
                   "スライドは K_t = 1 を「不透明」、K_0 を「不透明に近い」、K_1 を「透明に近い」"
                   "とする。式のとおりなら、どちらの端が透明で、どちらが不透明か？ p を大きくすると"
                   "より透明に見えるか？"));
    const double qsize = wide ? 10 : 7.5;
    const Box qm = c.measure(question, qsize, Face::Text, q.w - 16);
    c.rect(q.x, y, q.w, qm.h + 14, &pale, &okabe_ito::orange, 1);
    c.text(question, q.x + 8, y + 7, {}, qsize, kInk, Face::Text, q.w - 16);
}

}  // namespace

Drawing prepare_transparency(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<TransparencyData>();
    const Material* found = nullptr;
    for (const Material& m : in.scene.materials)
        if (m.transparent) {
            found = &m;
            break;
        }
    if (found) {
        d->K_0 = found->K_0, d->K_1 = found->K_1, d->p = found->p;
        d->source = mixed("K_0, K_1, p: " + in.name + ", material '" + found->name + "'");
    } else if (r.scene.empty()) {
        const Material m;  // the scene model's default transparent parameters
        d->K_0 = m.K_0, d->K_1 = m.K_1, d->p = m.p;
        d->source =
            mixed("K_0, K_1, p: the default transparent material (K_0 = 0.9, K_1 = 0.2, p = 2)");
    } else {
        throw InputError(ErrorCode::BadReference, in.label,
                         "no transparent material in this scene: the transparency figure plots "
                         "K_0, K_1 and p of one (set \"transparent\" in a material)");
    }
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_transparency(c, *d); };
    return out;
}

// --- figure 9 --------------------------------------------------------------------------------

namespace {

void draw_rendering_equation(Canvas& c) {
    const Box box =
        frame(c, "The rendering equation and what the local model keeps of it",
              "レンダリング方程式と局所照明モデル",
              c.note("Kajiya's three-point form; the local model replaces the integral "
                     "by the direct light of each source",
                     "Kajiya の 3 点形式; 局所照明モデルは積分を各光源からの直接光で置き換える"));
    const bool wide = c.width() / c.height() > 1.5;
    // The equation across the top.
    const std::string eq =
        "<i>I</i>(<i>x</i>, <i>x</i>′) = <i>g</i>(<i>x</i>, <i>x</i>′) [ "
        "<i>ε</i>(<i>x</i>, <i>x</i>′) + ∫<sub><i>S</i></sub> "
        "<i>ρ</i>(<i>x</i>, <i>x</i>′, <i>x</i>″) <i>I</i>(<i>x</i>′, "
        "<i>x</i>″) d<i>x</i>″ ]";
    const Box e =
        c.text(eq, box.x + box.w / 2, box.y + 4, {0.5, 0}, wide ? 17 : 14, kInk, Face::Math);
    const double top = e.y + e.h + 10;
    const Box left = wide ? Box{box.x, top, box.w * 0.55, box.y + box.h - top}
                          : Box{box.x, top, box.w, (box.y + box.h - top) * 0.42};
    const Box right = wide ? Box{box.x + left.w + 14, top, box.w - left.w - 14, left.h}
                           : Box{box.x, top + left.h + 6, box.w, box.y + box.h - top - left.h - 6};
    // Three surfaces: x (where light arrives, seen by the eye), x′ (reflecting), x″ (the rest of
    // the world); arrows x″ → x′ → x.
    const double W = left.w, H = left.h;
    const double xx = left.x + W * 0.16, xy = left.y + H * 0.78;
    const double px = left.x + W * 0.58, py = left.y + H * 0.78;
    // x″'s surface: a square of side 2 · half, inside the panel.
    const double half = std::min(30.0, H * 0.22);
    const double qx = left.x + W * 0.86, qy = left.y + std::max(H * 0.16, half + 2);
    const Rgb ground{0.90, 0.90, 0.91};
    c.rect(left.x, xy + 4, W * 0.95, 10, &ground, nullptr);
    c.line(left.x, xy + 4, left.x + W * 0.95, xy + 4, kInk, 1.2);
    c.polygon({qx - 40, qy - half, qx + 30, qy - half, qx + 30, qy + half, qx - 40, qy + half},
              &ground, &kInk, 1.2);
    // A few of the other x″ (the integral gathers them all).
    for (int k = 0; k < 4; ++k) {
        const double a = (150 + 28 * k) * kDeg;
        const double sx = qx - 40, sy = qy - half * 0.8 + half * 0.53 * k;
        (void)a;
        c.arrow(sx, sy, px + 6 * (k - 1.5), py - 10, kLight, 1.0, 6);
    }
    c.arrow(qx - 40, qy, px, py - 8, okabe_ito::orange, 2.2, 10);
    c.arrow(px - 4, py - 4, xx + 6, xy - 4, okabe_ito::blue, 2.6, 11);
    const Rgb* none = nullptr;
    (void)none;
    c.circle(xx, xy, 5, &kInk, &kWhite);
    c.circle(px, py, 5, &kInk, &kWhite);
    c.circle(qx - 40, qy, 5, &kInk, &kWhite);
    c.text("<i>x</i>", xx, xy + 16, {0.5, 0}, 15, kInk, Face::Math);
    c.text("<i>x</i>′", px, py + 16, {0.5, 0}, 15, kInk, Face::Math);
    c.text("<i>x</i>″", qx - 48, qy, {1, 0.5}, 15, kInk, Face::Math);
    c.text("<i>I</i>(<i>x</i>, <i>x</i>′), <i>g</i>, <i>ε</i>", (xx + px) / 2, (xy + py) / 2 - 12,
           {0.5, 1}, 12, okabe_ito::blue, Face::Math, 0, true);
    c.text("<i>I</i>(<i>x</i>′, <i>x</i>″)", (px + qx) / 2 - 14, (py + qy) / 2 - (wide ? 0 : 8),
           {1, 0.5}, 12, okabe_ito::orange, Face::Math, 0, true);
    c.text("<i>ρ</i>(<i>x</i>, <i>x</i>′, <i>x</i>″)", px + 8, py - 22, {0, 1}, 12, kInk,
           Face::Math, 0, true);
    // The eye looking at x.
    c.circle(xx - 10, left.y + H * 0.25, 7, &kWhite, &kInk);
    c.circle(xx - 8, left.y + H * 0.25, 3, &kInk, nullptr);
    c.line(xx - 8, left.y + H * 0.25 + 8, xx, xy - 6, kGrey, 0.8, {3, 3});

    // The glossary and the local model.
    double y = right.y;
    struct Term {
        const char* sym;
        const char* en;
        const char* ja;
    };
    const Term terms[] = {
        {"<i>I</i>(<i>x</i>, <i>x</i>′)", "light transported from x′ to x", "2点間伝達光度"},
        {"<i>g</i>(<i>x</i>, <i>x</i>′)", "geometry and visibility between the two points",
         "2点間発光伝達率（透過率）"},
        {"<i>ε</i>(<i>x</i>, <i>x</i>′)", "light emitted from x′ towards x", "発光"},
        {"<i>ρ</i>(<i>x</i>, <i>x</i>′, <i>x</i>″)", "three-point reflectance", "3点間反射伝達率"},
        {"∫ … d<i>x</i>″", "the light reflected from the whole scene", "世界中反射光"},
    };
    const double size = wide ? 10.5 : 7.5;
    for (const Term& t : terms) {
        const Box s = c.text(t.sym, right.x, y, {}, size, kInk, Face::Math);
        const Box b = c.text(escape(c.tr(t.en, t.ja)), right.x + 92, y, {}, size, kInk, Face::Text,
                             right.w - 92);
        y += std::max(s.h, b.h) + 2;
    }
    y += 8;
    y += c.text("<b>" +
                    escape(c.tr("The local model: direct light only", "局所照明モデル: 直接光のみ",
                                true)) +
                    "</b>",
                right.x, y, {}, size + 1.5, okabe_ito::blue, Face::Text, right.w)
             .h +
         3;
    for (Formula f :
         {Formula::LocalModel, Formula::L_d, Formula::L_r, Formula::L_c_Tenth, Formula::L_t}) {
        y += c.text(math(formula_text(f)), right.x + 8, y, {}, size, kInk, Face::Math, right.w - 8)
                 .h +
             1;
    }
    y += 4;
    c.text(mixed(c.tr("The integral over x″ becomes one term per light source; the light arriving "
                      "from other surfaces is left out (L_c stands in for it).",
                      "x″ についての積分は光源ごとの 1 項になり、他の面から来る光は省かれる（L_c "
                      "がその代わり）。")),
           right.x, y, {}, size - 0.5, kGrey, Face::Text, right.w);
}

}  // namespace

Drawing prepare_rendering_equation(const Request&, const SceneInput&) {
    Drawing out;
    out.draw = [](Canvas& c, int) { draw_rendering_equation(c); };
    return out;
}

}  // namespace shadelab::figures
