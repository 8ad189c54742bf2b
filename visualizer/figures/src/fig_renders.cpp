// Figures 5 to 8, drawn from renders: the reflection sequence, flat / Gouraud / Phong at two
// tessellations with their lighting counts, Mach bands along one row (the trace's pixel
// records), and the flagship scene as the chapter's opening picture.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "figures_internal.h"
#include "shadelab/error.h"
#include "shadelab/formula.h"
#include "shadelab/geometry.h"

namespace shadelab::figures {

namespace {

struct Picture {
    std::vector<std::uint8_t> rgb;
    int w = 0, h = 0;
    RenderStats stats;
};

Picture picture(const Scene& scene, int w, int h, std::optional<ShadingMode> shading = {}) {
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.shading = shading;
    Picture p;
    const Image img = render_plain(scene, ro, &p.stats);
    p.rgb = to_rgb(img);
    p.w = img.width;
    p.h = img.height;
    return p;
}

// The picture fitted into a box keeping its aspect; returns where it went.
Box place(Canvas& c, const Picture& p, Box b, bool nearest = false) {
    const double s = std::min(b.w / p.w, b.h / p.h);
    const Box at{b.x + (b.w - p.w * s) / 2, b.y + (b.h - p.h * s) / 2, p.w * s, p.h * s};
    c.image(p.rgb, p.w, p.h, at.x, at.y, at.w, at.h, nearest);
    c.rect(at.x, at.y, at.w, at.h, nullptr, &kGrey, 0.5);
    return at;
}

std::string count_text(std::uint64_t n) {
    std::string s = std::to_string(n), out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (i && (s.size() - i) % 3 == 0) out += ",";
        out += s[i];
    }
    return out;
}

// A sphere object's centre and radius, from its mesh (the mean of its vertices, the largest
// distance to them).
bool sphere_of(const Object& o, glm::vec3& centre, float& radius) {
    if (o.kind != ObjectKind::Sphere || o.mesh.positions.empty()) return false;
    glm::vec3 sum(0.0f);
    for (const glm::vec3& p : o.mesh.positions) sum += p;
    centre = sum / float(o.mesh.positions.size());
    radius = 0;
    for (const glm::vec3& p : o.mesh.positions) radius = std::max(radius, glm::length(p - centre));
    return true;
}

// --- figure 5 --------------------------------------------------------------------------------

struct SequenceData {
    std::string name;
    std::vector<Picture> pictures;  // 4
    // Made transparent in 3 and 4: the largest sphere (its index, its scene name, its
    // coefficients), or, index -1, the scene's own transparent materials.
    int transparent_index = -1;
    std::string transparent_name, transparent_params;
};

// The object made transparent: its scene name in English (scene names are English),
// "物体 N" in Japanese.
std::string transparent_words(const Canvas& c, const SequenceData& d) {
    if (d.transparent_index < 0)
        return c.note("the scene's transparent materials", "シーンの透明な材質");
    const std::string index = std::to_string(d.transparent_index);
    return c.note(escape(d.transparent_name) + " (object " + index + ", ", "物体 " + index + " (") +
           mixed(d.transparent_params) + ")";
}

void draw_sequence(Canvas& c, const SequenceData& d) {
    const Box box =
        frame(c, "The slide's example pictures, in the slide's order",
              "スライドの例の絵を、スライドの順に",
              c.note("scene ", "シーン ") + escape(d.name) + " · " +
                  c.note("transparent in 3 and 4: ", "3 と 4 で透明: ") + transparent_words(c, d) +
                  " · " + c.note("ambient ×3 in 4", "4 で環境光 ×3"));
    // Two by two. On a slide each picture takes its cell's height and its heading stands
    // beside it (the pictures are 4:3, the cells wider); in a column the heading is above.
    const bool wide = c.width() / c.height() > 1.5;
    const double gap = 10;
    const double cw = (box.w - gap) / 2, ch = (box.h - gap) / 2;
    const char* names_en[] = {"diffuse only", "+ specular", "+ transparency", "stronger ambient"};
    const char* names_ja[] = {"拡散反射のみ", "+ 鏡面反射", "+ 透過", "環境光を強く"};
    const char* formulas[] = {"L = L_d + L_c", "L = L_d + L_r + L_c", "L = L_t", "L = L_t, L_c ×3"};
    for (int k = 0; k < 4; ++k) {
        const double x = box.x + (k % 2) * (cw + gap), y = box.y + (k / 2) * (ch + gap);
        const Picture& p = d.pictures[std::size_t(k)];
        const double pic_w = wide ? std::min(cw * 0.66, ch * p.w / p.h) : 0;
        const double tx = wide ? x + pic_w + 8 : x, tw = wide ? cw - pic_w - 8 : cw;
        const Box head = c.text(
            "<b>" + std::to_string(k + 1) + "</b>  " + escape(c.tr(names_en[k], names_ja[k], true)),
            tx, y, {}, wide ? 12.5 : 10, kInk, Face::Text, tw);
        const Box f = c.text(math(formulas[k]), tx, head.y + head.h + 2, {}, wide ? 11.5 : 9,
                             okabe_ito::blue, Face::Math, tw);
        if (wide)
            place(c, p, {x, y, pic_w, ch});
        else
            place(c, p, {x, f.y + f.h + 3, cw, y + ch - (f.y + f.h + 3)});
    }
}

}  // namespace

Drawing prepare_reflection_sequence(const Request&, const SceneInput& in) {
    auto d = std::make_shared<SequenceData>();
    d->name = in.name;
    const Scene& scene = in.scene;
    if (scene.lights.empty())
        throw InputError(ErrorCode::BadReference, in.label,
                         "the scene has no light: nothing to reflect");
    // The slide's order: diffuse only, + specular, + transparency, stronger ambient (the
    // scene's ambient in 1-3, three times it in 4). Steps 3 and 4's transparent object: the scene's
    // own transparent materials, or else its largest sphere made transparent with the default K_0,
    // K_1, p.
    Scene s4 = scene;
    bool any = false;
    for (const Material& m : scene.materials) any = any || m.transparent;
    if (any) {
        d->transparent_index = -1;
    } else {
        int best = -1;
        float best_r = 0;
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            glm::vec3 centre;
            float r;
            if (sphere_of(scene.objects[k], centre, r) && r > best_r) best = int(k), best_r = r;
        }
        if (best < 0) best = int(scene.objects.size()) - 1;
        if (best < 0)
            throw InputError(ErrorCode::BadReference, in.label, "the scene has no objects");
        Material glass = scene.materials[s4.objects[std::size_t(best)].material];
        glass.transparent = true;
        glass.name += " (transparent)";
        s4.materials.push_back(glass);
        s4.objects[std::size_t(best)].material = std::uint32_t(s4.materials.size() - 1);
        d->transparent_index = best;
        d->transparent_name = scene.objects[std::size_t(best)].name;
        d->transparent_params = "K_0 = " + format_number(glass.K_0, 2) +
                                ", K_1 = " + format_number(glass.K_1, 2) +
                                ", p = " + format_exponent(glass.p);
    }
    Scene s1 = scene, s2 = scene, s3 = s4;
    for (Material& m : s1.materials) {
        m.K_r = glm::vec3(0.0f);
        m.transparent = false;
    }
    for (Material& m : s2.materials) m.transparent = false;
    for (Material& m : s4.materials) {  // stronger ambient: three times the scene's
        m.ambient_constant *= 3.0f;
        m.ambient_fraction = std::min(1.0f, 3.0f * m.ambient_fraction);
    }
    // Wide enough to stay sharp on a projected slide (a quarter of a 1920-pixel page).
    const int w = 560, h = std::max(1, int(std::lround(560.0 * scene.height / scene.width)));
    for (const Scene* s : {&s1, &s2, &s3, &s4}) d->pictures.push_back(picture(*s, w, h));
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_sequence(c, *d); };
    return out;
}

// --- figure 6 --------------------------------------------------------------------------------

namespace {

struct ShadingsData {
    std::string name;
    std::uint64_t triangles[2] = {0, 0};
    Picture pictures[2][3];  // [tessellation][flat, gouraud, phong]
    int hx = 0, hy = 0;      // the Phong highlight (its brightest pixel, coarse)
    float gouraud_at = 0, phong_at = 0;
};

float brightness(const Picture& p, int x, int y) {
    const std::uint8_t* q = &p.rgb[(std::size_t(y) * std::size_t(p.w) + std::size_t(x)) * 3];
    return (float(q[0]) + float(q[1]) + float(q[2])) / (3 * 255.0f);
}

void draw_shadings(Canvas& c, const ShadingsData& d) {
    const Box box = frame(c, "Flat, Gouraud and Phong shading at two tessellations",
                          "2 段階の分割でのフラット・グーロー・フォンシェーディング",
                          c.note("scene ", "シーン ") + escape(d.name) + " · " +
                              c.note("lighting evaluations: the renderer's own count",
                                     "照明計算の回数はレンダラーの計数"));
    const bool wide = c.width() / c.height() > 1.5;
    const double label_w = 78;
    const double cw = (box.w - label_w) / 3, top = box.y + 16;
    const double ch = (box.y + box.h - top) / 2;
    const char* modes_en[] = {"flat", "Gouraud", "Phong"};
    const char* modes_ja[] = {"フラット", "グーロー", "フォン"};
    for (int m = 0; m < 3; ++m)
        c.text("<b>" + escape(c.tr(modes_en[m], modes_ja[m])) + "</b>",
               box.x + label_w + cw * (m + 0.5), box.y, {0.5, 0}, 12, kInk);
    for (int t = 0; t < 2; ++t) {
        const double y = top + t * ch;
        c.text(escape(c.tr(t == 0 ? "coarse" : "fine", t == 0 ? "粗い分割" : "細かい分割")) + "\n" +
                   count_text(d.triangles[t]) + c.tr(" triangles", " 三角形"),
               box.x, y + ch / 2 - 8, {0, 0.5}, 10, kInk, Face::Text, label_w - 4);
        for (int m = 0; m < 3; ++m) {
            const Picture& p = d.pictures[t][m];
            const double x = box.x + label_w + cw * m;
            const double below = c.language() == Language::JapaneseEnglish ? 30 : 22;
            const Box at = place(c, p, {x + 4, y + 2, cw - 8, ch - below});
            c.text(escape(c.tr("lighting evaluations:", "照明計算:", true)) + " " +
                       count_text(p.stats.lighting_evaluations),
                   x + cw / 2, at.y + at.h + 3, {0.5, 0}, wide ? 9 : 7, kInk, Face::Text, cw - 4);
            if (t == 0 && m >= 1) {
                // Where Phong's highlight is; Gouraud misses it between the vertices.
                const double hx = at.x + (d.hx + 0.5) * at.w / p.w;
                const double hy = at.y + (d.hy + 0.5) * at.h / p.h;
                const Rgb col = okabe_ito::orange;
                c.circle(hx, hy, at.w * 0.09, nullptr, &col, 1.6);
                if (m == 1)
                    c.text(c.tr("highlight lost", "ハイライトが消える") + "\n" +
                               format_number(d.gouraud_at, 2) + c.tr(" here vs ", " (フォン ") +
                               format_number(d.phong_at, 2) + c.tr(" in Phong", ")"),
                           at.x + 4, at.y + at.h - 4, {0, 1}, 8.5, kInk, Face::Text, 0, true);
            }
        }
    }
}

}  // namespace

Drawing prepare_shadings(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<ShadingsData>();
    d->name = in.name;
    const Scene& scene = in.scene;
    std::optional<std::size_t> which = r.selection.object;
    if (which && *which >= scene.objects.size())
        throw InputError(ErrorCode::BadReference, in.label,
                         "no object " + std::to_string(*which) + ": the scene has " +
                             std::to_string(scene.objects.size()) + " objects");
    glm::vec3 centre;
    float radius = 0;
    if (which) {
        if (!sphere_of(scene.objects[*which], centre, radius))
            throw InputError(ErrorCode::BadReference, in.label,
                             "object " + std::to_string(*which) +
                                 " is not a sphere: the "
                                 "shadings figure re-tessellates a sphere");
    } else {
        for (std::size_t k = 0; k < scene.objects.size() && !which; ++k)
            if (sphere_of(scene.objects[k], centre, radius)) which = k;
        if (!which)
            throw InputError(ErrorCode::BadReference, in.label,
                             "the scene has no sphere: the shadings figure draws one at two "
                             "tessellations");
    }
    Scene coarse = scene;
    Scene fine = scene;
    const std::size_t tris = scene.objects[*which].mesh.triangles.size();
    fine.objects[*which].mesh = make_uv_sphere(centre, radius, 32, 48);
    d->triangles[0] = tris;
    d->triangles[1] = fine.objects[*which].mesh.triangles.size();
    const int w = 240, h = std::max(1, int(std::lround(240.0 * scene.height / scene.width)));
    const ShadingMode modes[] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    for (int m = 0; m < 3; ++m) {
        d->pictures[0][m] = picture(coarse, w, h, modes[m]);
        d->pictures[1][m] = picture(fine, w, h, modes[m]);
    }
    // The brightest pixel of the coarse Phong picture: the highlight.
    const Picture& ph = d->pictures[0][2];
    float best = -1;
    for (int y = 0; y < ph.h; ++y)
        for (int x = 0; x < ph.w; ++x)
            if (brightness(ph, x, y) > best) best = brightness(ph, x, y), d->hx = x, d->hy = y;
    d->phong_at = best;
    d->gouraud_at = brightness(d->pictures[0][1], d->hx, d->hy);
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_shadings(c, *d); };
    return out;
}

// --- figure 7 --------------------------------------------------------------------------------

namespace {

struct MachData {
    std::string name;
    int row = 0, width = 0, height = 0;
    Picture flat, gouraud;
    std::vector<float> flat_profile, gouraud_profile;  // per column; < 0: background
    std::vector<float> flat_perceived;                 // the illustration (perceived())
    std::vector<int> flat_edges;                       // columns where a flat span starts
};

}  // namespace

std::vector<float> row_profile(const Trace& t, int width, std::vector<int>* edges) {
    std::vector<float> out(std::size_t(width), -1.0f);
    for (const ScanlineRecord& s : t.scanlines) {
        if (s.pixel_count == 0) continue;
        if (edges) edges->push_back(s.first_x);
        for (std::uint32_t i = 0; i < s.pixel_count; ++i) {
            const PixelRecord& p = t.pixels[s.first_pixel + i];
            if (!(p.flags & PixelDepthPass)) continue;
            const glm::vec3 v = glm::clamp(p.I_p, 0.0f, 1.0f);
            out[std::size_t(s.first_x + int(i))] = (v.r + v.g + v.b) / 3;
        }
    }
    return out;
}

namespace {

// What the eye makes of a row (an illustration, not a measurement): each column's intensity
// plus `gain` times its difference from a Gaussian-weighted mean of its neighbours (σ =
// `sigma` columns), a centre-surround model of lateral inhibition. At a step it overshoots on
// the bright side and undershoots on the dark side: the Mach bands. Background columns (< 0)
// count as black, as the picture shows them; they get no value (-1).
std::vector<float> perceived(const std::vector<float>& row, double sigma, double gain) {
    const int n = int(row.size()), r = int(std::ceil(3 * sigma));
    std::vector<float> out(row.size(), -1.0f);
    for (int x = 0; x < n; ++x) {
        if (row[std::size_t(x)] < 0) continue;
        double sum = 0, weight = 0;
        for (int k = -r; k <= r; ++k) {
            const int at = std::clamp(x + k, 0, n - 1);
            const double w = std::exp(-0.5 * k * k / (sigma * sigma));
            sum += w * std::max(0.0f, row[std::size_t(at)]);
            weight += w;
        }
        const double v = row[std::size_t(x)];
        out[std::size_t(x)] = float(v + gain * (v - sum / weight));
    }
    return out;
}

void draw_mach(Canvas& c, const MachData& d) {
    const Box box = frame(c, "Mach bands: one row's intensity under flat and Gouraud shading",
                          "マッハバンド: フラットとグーローでの 1 行の明るさ",
                          c.note("scene ", "シーン ") + escape(d.name) + " · " +
                              c.note("row ", "行 ") + std::to_string(d.row) + " · " +
                              c.note("the profiles are the trace's pixel records of that row; "
                                     "the perceived brightness is a schematic (lateral "
                                     "inhibition), not a measurement",
                                     "明るさの曲線はその行の画素の記録; 知覚される明るさは側抑制の"
                                     "模式図で、測ったものではない"));
    const bool wide = c.width() / c.height() > 1.5;
    const double label_size = wide ? 10 : 8;
    // The strips' names on two lines in ja+en, and the strips start after the longer one.
    const std::string flat_label = escape(c.tr("flat", "フラット", true));
    const std::string gouraud_label = escape(c.tr("Gouraud", "グーロー", true));
    const double label_w =
        std::max(c.measure(flat_label, label_size).w, c.measure(gouraud_label, label_size).w);
    const double strip_h = box.h * 0.17;
    const double x0 = box.x + std::max(30.0, label_w + 12), w = box.x + box.w - 8 - x0;
    // The strips: the rows around `row`, full width, the row marked.
    const int half = std::max(4, int(std::lround(double(d.width) * strip_h / w / 2)));
    const int y0 = std::clamp(d.row - half, 0, std::max(0, d.height - 2 * half));
    auto strip = [&](const Picture& p, double y, const std::string& label) {
        std::vector<std::uint8_t> rgb;
        const int rows = std::min(2 * half, p.h - y0);
        rgb.insert(rgb.end(), p.rgb.begin() + std::ptrdiff_t(y0) * p.w * 3,
                   p.rgb.begin() + std::ptrdiff_t(y0 + rows) * p.w * 3);
        c.image(rgb, p.w, rows, x0, y, w, strip_h, true);
        const double ry = y + (d.row - y0 + 0.5) * strip_h / rows;
        c.line(x0 - 6, ry, x0, ry, okabe_ito::vermillion, 1.6);
        c.line(x0 + w, ry, x0 + w + 6, ry, okabe_ito::vermillion, 1.6);
        c.text(label, x0 - 8, y + strip_h / 2, {1, 0.5}, label_size, kInk);
    };
    strip(d.flat, box.y, flat_label);
    strip(d.gouraud, box.y + strip_h + 4, gouraud_label);
    // The profile, with room above it for the axis's name and below for the ticks' note.
    const double axis_size = wide ? 10 : 8;
    const Box axis_name =
        c.measure(escape(c.tr("intensity (mean of r, g, b)", "明るさ（r, g, b の平均）")),
                  axis_size, Face::Text, w - 8);
    // The legend's entries, under the plot side by side: their height is the plot's loss.
    const double size = wide ? 9.5 : 7, sample = 22, pad = 5, gap = 12, legend_top = 22;
    const std::string entries[] = {
        escape(c.tr("flat: a step at every edge", "フラット: 辺ごとに段差")),
        escape(
            c.tr("Gouraud: continuous, its slope still jumps", "グーロー: 連続だが傾きが変わる")),
        escape(c.tr("flat as the eye sees it (schematic): a bright and a dark band at each "
                    "edge, the Mach bands",
                    "目に見えるフラットの明るさ（模式図）: 各辺に明暗の帯、マッハバンド")),
    };
    const Rgb seen = okabe_ito::green;
    const Rgb colours[] = {okabe_ito::vermillion, okabe_ito::blue, seen};
    const std::vector<double> dashes[] = {{}, {5, 2.5}, {}};
    const double widths[] = {2.6, 1.8, 1.2};
    const double entry_w = (w - 2 * gap) / 3, text_w = entry_w - sample - pad;
    double legend_h = 0;
    for (const std::string& e : entries)
        legend_h = std::max(legend_h, c.measure(e, size, Face::Text, text_w).h);
    const double py = box.y + 2 * strip_h + 10 + axis_name.h;
    const double ph = box.y + box.h - py - legend_top - legend_h - 2;
    const Box area{x0, py, w, ph};
    const double top = 1.1;  // room for the perceived overshoot
    auto Y = [&](double v) { return area.y + area.h * (1 - v / top); };
    for (double v : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const double y = Y(v);
        c.line(area.x, y, area.x + area.w, y, kLight, 0.6);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        c.text(buf, area.x - 4, y, {1, 0.5}, wide ? 9 : 7.5, kGrey);
    }
    c.line(area.x, area.y + area.h, area.x + area.w, area.y + area.h, kInk, 1);
    c.line(area.x, area.y, area.x, area.y + area.h, kInk, 1);
    auto X = [&](double col) { return area.x + col / d.width * area.w; };
    for (int e : d.flat_edges) c.line(X(e), area.y + area.h, X(e), area.y + area.h + 4, kGrey, 0.7);
    auto curve = [&](const std::vector<float>& pr, Rgb col, double lw, std::vector<double> dash,
                     bool steps) {
        std::vector<double> xy;
        for (std::size_t k = 0; k < pr.size(); ++k) {
            if (pr[k] < 0) {
                c.polyline(xy, col, lw, dash);
                xy.clear();
                continue;
            }
            const double v = std::min(double(pr[k]), top);
            if (steps) {
                xy.push_back(X(double(k)));
                xy.push_back(Y(v));
                xy.push_back(X(double(k) + 1));
                xy.push_back(Y(v));
            } else {
                xy.push_back(X(double(k) + 0.5));
                xy.push_back(Y(v));
            }
        }
        c.polyline(xy, col, lw, dash);
    };
    curve(d.flat_profile, okabe_ito::vermillion, 2.6, {}, true);
    curve(d.gouraud_profile, okabe_ito::blue, 1.8, {5, 2.5}, false);
    curve(d.flat_perceived, seen, 1.2, {}, false);
    c.text(escape(c.tr("x (pixel column)", "x（画素の列）")), area.x + area.w, area.y + area.h + 6,
           {1, 0}, axis_size, kInk);
    c.text(escape(c.tr("intensity (mean of r, g, b)", "明るさ（r, g, b の平均）")), area.x + 4,
           area.y - 2, {0, 1}, axis_size, kInk, Face::Text, w - 8);
    c.text(escape(c.tr("ticks: where a triangle's span starts", "目盛り: 三角形の区間の始まり")),
           area.x, area.y + area.h + 6, {0, 0}, wide ? 8.5 : 7, kGrey, Face::Text, area.w * 0.55);
    // The legend under the plot, its entries side by side.
    double y = area.y + area.h + legend_top;
    for (int k = 0; k < 3; ++k) {
        const double lx = area.x + k * (entry_w + gap);
        const double mid = y + size * 0.65;
        c.line(lx, mid, lx + sample, mid, colours[k], widths[k], dashes[k]);
        c.text(entries[k], lx + sample + pad, y, {}, size, kInk, Face::Text, text_w);
    }
}

}  // namespace

Drawing prepare_mach_bands(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<MachData>();
    d->name = in.name;
    const Scene& scene = in.scene;
    d->width = scene.width;
    d->height = scene.height;
    d->row = r.selection.row.value_or(r.selection.scanline.value_or(scene.height / 2));
    if (d->row < 0 || d->row >= scene.height)
        throw InputError(ErrorCode::BadReference, in.label,
                         "no row " + std::to_string(d->row) + ": the image has rows 0 to " +
                             std::to_string(scene.height - 1));
    TraceOptions to;
    to.region_y0 = d->row;
    to.region_y1 = d->row + 1;
    for (ShadingMode m : {ShadingMode::Flat, ShadingMode::Gouraud}) {
        RenderOptions ro;
        ro.shading = m;
        Traced t = render_traced(scene, ro, to);
        Picture p;
        p.rgb = to_rgb(t.image);
        p.w = t.image.width;
        p.h = t.image.height;
        p.stats = t.stats;
        if (m == ShadingMode::Flat) {
            d->flat = std::move(p);
            d->flat_profile = row_profile(t.trace, scene.width, &d->flat_edges);
            d->flat_perceived = perceived(d->flat_profile, 2.5, 0.9);
        } else {
            d->gouraud = std::move(p);
            d->gouraud_profile = row_profile(t.trace, scene.width, nullptr);
        }
    }
    if (std::all_of(d->flat_profile.begin(), d->flat_profile.end(), [](float v) { return v < 0; }))
        throw InputError(ErrorCode::BadReference, in.label,
                         "row " + std::to_string(d->row) +
                             " crosses no surface: choose a row through an object (--row)");
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_mach(c, *d); };
    return out;
}

// --- figure 8 --------------------------------------------------------------------------------

namespace {

struct FlagshipData {
    std::string name;
    Picture picture;
    std::size_t objects = 0, lights = 0, triangles = 0;
    bool shadows = false;
};

void draw_flagship(Canvas& c, const FlagshipData& d) {
    const bool wide = c.width() / c.height() > 1.5;
    const Rgb dark{0.06, 0.07, 0.10};
    c.rect(0, 0, c.width(), c.height(), &dark, nullptr);
    const Box pic = wide ? Box{0, 0, c.height() * d.picture.w / d.picture.h, c.height()}
                         : Box{(c.width() - c.height() * 0.6 * d.picture.w / d.picture.h) / 2, 0,
                               c.height() * 0.6 * d.picture.w / d.picture.h, c.height() * 0.6};
    c.image(d.picture.rgb, d.picture.w, d.picture.h, pic.x, pic.y, pic.w, pic.h, false);
    const Box side = wide ? Box{pic.w + 22, 28, c.width() - pic.w - 40, c.height() - 50}
                          : Box{18, pic.h + 10, c.width() - 36, c.height() - pic.h - 16};
    double y = side.y;
    const Rgb light{0.93, 0.93, 0.95}, soft{0.70, 0.72, 0.78};
    y += c.text("<b>" + escape(c.tr("4. Shading", "4. シェーディング")) + "</b>", side.x, y, {},
                wide ? 24 : 18, light, Face::Text, side.w)
             .h;
    if (c.language() != Language::English)
        y += c.text(c.language() == Language::Japanese ? "濃淡づけ・陰影付け" : "Shading", side.x,
                    y, {}, wide ? 13 : 10, soft)
                 .h;
    y += wide ? 18 : 6;
    const char* items_en[] = {"lighting: the local illumination model",
                              "flat, Gouraud and Phong shading", "shadows"};
    const char* items_ja[] = {"照明: 局所照明モデル", "フラット・グーロー・フォンシェーディング",
                              "影づけ"};
    for (int k = 0; k < 3; ++k)
        y += c.text("• " + escape(c.tr(items_en[k], items_ja[k])), side.x, y, {}, wide ? 12.5 : 9.5,
                    light, Face::Text, side.w)
                 .h +
             (wide ? 4 : 1);
    if (!wide) return;
    y += 18;
    c.text(escape(d.name) + "\n" + std::to_string(d.objects) + c.tr(" objects, ", " 物体, ") +
               count_text(d.triangles) + c.tr(" triangles, ", " 三角形, ") +
               std::to_string(d.lights) +
               c.tr(d.shadows ? " light with shadows" : " light",
                    d.shadows ? " 光源（影あり）" : " 光源") +
               "\n" + c.tr("Phong shading, ", "フォンシェーディング, ") +
               count_text(d.picture.stats.lighting_evaluations) +
               c.tr(" lighting evaluations", " 回の照明計算"),
           side.x, side.y + side.h, {0, 1}, 9.5, soft, Face::Text, side.w);
}

}  // namespace

Drawing prepare_flagship(const Request&, const SceneInput& in) {
    auto d = std::make_shared<FlagshipData>();
    d->name = in.name;
    const Scene& scene = in.scene;
    d->picture = picture(scene, scene.width, scene.height, ShadingMode::Phong);
    d->objects = scene.objects.size();
    d->lights = scene.lights.size();
    d->triangles = triangle_count(scene);
    for (const Light& l : scene.lights) d->shadows = d->shadows || l.shadows;
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw_flagship(c, *d); };
    return out;
}

}  // namespace shadelab::figures
