// Figure 2, normal averaging (§4.4.2 step 1): the m faces around one vertex seen in 3-D
// with their normals N_1 … N_m and N_v = Σ N_i / m, the same faces flattened into a fan,
// and the sum with the recorded numbers (the trace's NormalRecord and its contributions).
#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "figures_internal.h"
#include "shadelab/derivation.h"
#include "shadelab/error.h"

namespace shadelab::figures {

namespace {

struct AveragingData {
    SceneInput in;
    Trace trace;
    std::uint32_t object = 0, vertex = 0;
    std::uint32_t record = 0;  // its NormalRecord
    double azimuth = 30, elevation = 35;
};

const Rgb kFaceColours[] = {okabe_ito::blue,   okabe_ito::orange,   okabe_ito::green,
                            okabe_ito::purple, okabe_ito::sky_blue, okabe_ito::vermillion,
                            okabe_ito::yellow};

std::string vec_text(glm::vec3 v) {
    return "(" + format_number(v.x, 3) + ", " + format_number(v.y, 3) + ", " +
           format_number(v.z, 3) + ")";
}

void draw(Canvas& c, const AveragingData& d) {
    const Trace& t = d.trace;
    const NormalRecord& n = t.normals[d.record];
    const Mesh& mesh = d.in.scene.objects[d.object].mesh;
    const glm::vec3 P = mesh.positions[d.vertex];
    const std::string caption =
        c.note("scene ", "シーン ") + escape(d.in.name) + " · " + c.note("object ", "物体 ") +
        std::to_string(d.object) + ", " + c.note("vertex ", "頂点 ") + std::to_string(d.vertex) +
        ", m = " + std::to_string(n.m) + " · " + c.note("view: azimuth ", "視点: 方位角 ") +
        format_number(float(d.azimuth), 0) + "°, " + c.note("elevation ", "仰角 ") +
        format_number(float(d.elevation), 0) + "° · " +
        c.note("the numbers are the trace's normal record", "数値はトレースの法線の記録");
    const Box box = frame(c, "Vertex normal: the average N_v = ΣN_i / m of the faces around it",
                          "頂点法線: 周りの面の法線の平均 N_v = ΣN_i / m", caption);
    const bool wide = c.width() / c.height() > 1.5;
    Box view = box, fan = box, table = box;
    if (wide) {
        view.w = box.w * 0.36;
        fan.x = view.x + view.w + 6;
        fan.w = box.w * 0.22;
        table.x = fan.x + fan.w + 10;
        table.w = box.x + box.w - table.x;
    } else {
        view.w = box.w * 0.5;
        view.h = box.h * 0.5;
        fan.x = view.x + view.w;
        fan.w = box.w * 0.5;
        fan.h = view.h;
        table.y = view.y + view.h + 2;
        table.h = box.h - view.h - 2;
    }

    // --- the 3-D view: orthographic, from the azimuth and elevation about the vertex normal.
    const glm::vec3 up_n = glm::normalize(n.unit);
    const glm::vec3 helper = std::abs(up_n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 t1 = glm::normalize(glm::cross(helper, up_n));
    const glm::vec3 t2 = glm::cross(up_n, t1);
    const float az = float(d.azimuth * M_PI / 180), el = float(d.elevation * M_PI / 180);
    const glm::vec3 eye = glm::normalize(std::cos(el) * (std::cos(az) * t1 + std::sin(az) * t2) +
                                         std::sin(el) * up_n);
    glm::vec3 right = glm::cross(up_n, eye);
    right = glm::length(right) < 1e-4f ? t1 : glm::normalize(right);
    const glm::vec3 up = glm::cross(eye, right);
    // The faces, their centroids and the scale: the fan fills the view, normals included.
    struct Face3 {
        std::uint32_t k;  // contribution index within the record (0-based: N_{k+1})
        glm::vec3 p[3];
        glm::vec3 centre;
        float depth;
    };
    std::vector<Face3> faces;
    float edge = 0;
    for (std::uint32_t k = 0; k < n.m; ++k) {
        const NormalContribution& nc = t.contributions[n.first_contribution + k];
        const Triangle& tri = mesh.triangles[nc.face];
        Face3 f{k, {mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]}, {}, 0};
        f.centre = (f.p[0] + f.p[1] + f.p[2]) / 3.0f;
        f.depth = glm::dot(f.centre - P, eye);
        edge += glm::length(f.centre - P);
        faces.push_back(f);
    }
    edge /= float(std::max<std::uint32_t>(1, n.m));
    const float arrow_len = edge * 1.3f;
    float extent = 1e-6f;
    auto proj = [&](glm::vec3 p) { return glm::vec2(glm::dot(p - P, right), glm::dot(p - P, up)); };
    for (const Face3& f : faces) {
        for (const glm::vec3& p : f.p) extent = std::max(extent, glm::length(proj(p)));
        extent = std::max(
            extent, glm::length(proj(f.centre +
                                     t.contributions[n.first_contribution + f.k].N_i * arrow_len)));
    }
    extent = std::max(extent, glm::length(proj(P + up_n * arrow_len)));
    const double s = std::min(view.w, view.h - 10) / 2 / double(extent) * 0.86;
    const double vx = view.x + view.w / 2, vy = view.y + view.h / 2 + 6;
    auto X = [&](glm::vec3 p) { return vx + double(proj(p).x) * s; };
    auto Y = [&](glm::vec3 p) { return vy - double(proj(p).y) * s; };
    std::sort(faces.begin(), faces.end(),
              [](const Face3& a, const Face3& b) { return a.depth < b.depth; });
    for (const Face3& f : faces) {
        const Rgb col = kFaceColours[f.k % 7];
        const Rgb fill{0.55 + 0.45 * col.r, 0.55 + 0.45 * col.g, 0.55 + 0.45 * col.b};
        c.polygon({X(f.p[0]), Y(f.p[0]), X(f.p[1]), Y(f.p[1]), X(f.p[2]), Y(f.p[2])}, &fill, &kInk,
                  0.9, 0.55);
    }
    // The arrows first, then their labels, each at the first place around its tip that is
    // free of the labels already placed (N_v first: it is the figure's point).
    struct Label {
        std::string markup;
        double x, y, dx, dy;  // the tip, and the arrow's direction on the page
        double size;
        Rgb colour;
    };
    std::vector<Label> labels;
    const glm::vec3 tip_v = P + n.N_v * arrow_len * 1.2f;
    const glm::vec3 tip_u = P + n.unit * arrow_len * 1.2f;
    labels.push_back({math("N_v"), X(tip_v), Y(tip_v), X(tip_v) - X(P), Y(tip_v) - Y(P), 13,
                      okabe_ito::vermillion});
    for (const Face3& f : faces) {
        const Rgb col = kFaceColours[f.k % 7];
        const glm::vec3 N_i = t.contributions[n.first_contribution + f.k].N_i;
        const glm::vec3 tip = f.centre + N_i * arrow_len * 0.8f;
        c.circle(X(f.centre), Y(f.centre), 2, &col, nullptr);
        c.arrow(X(f.centre), Y(f.centre), X(tip), Y(tip), col, 1.6, 7);
        labels.push_back({math("N_" + std::to_string(f.k + 1)), X(tip), Y(tip),
                          X(tip) - X(f.centre), Y(tip) - Y(f.centre), 10.5, kInk});
    }
    // N_v (the mean, shorter than 1) solid, the unit normal N dashed beyond it.
    c.line(X(P), Y(P), X(tip_u), Y(tip_u), okabe_ito::vermillion, 1.2, {3, 3});
    c.arrow(X(P), Y(P), X(tip_v), Y(tip_v), okabe_ito::vermillion, 2.8, 10);
    c.circle(X(P), Y(P), 3.5, &okabe_ito::vermillion, &kWhite, 1);
    std::vector<Box> placed;
    const Box heading = c.measure(escape(c.tr("3-D view", "立体図")), 10);
    placed.push_back({view.x, view.y, heading.w, heading.h});
    auto free_at = [&](const Box& b) {
        for (const Box& o : placed)
            if (b.x < o.x + o.w && o.x < b.x + b.w && b.y < o.y + o.h && o.y < b.y + b.h)
                return false;
        return b.x >= view.x && b.x + b.w <= view.x + view.w + 4 && b.y >= view.y;
    };
    for (const Label& l : labels) {
        const Box m = c.measure(l.markup, l.size, Face::Math);
        const double len = std::max(1e-6, std::hypot(l.dx, l.dy));
        const double ux = l.dx / len, uy = l.dy / len;
        // Beyond the tip along the arrow, then turned to either side, then further out.
        Box best{l.x + ux * 9 - m.w / 2, l.y + uy * 9 - m.h / 2, m.w, m.h};
        bool found = false;
        for (double reach : {9.0, 16.0, 24.0}) {
            for (double turn : {0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.6, -2.6}) {
                const double cx = std::cos(turn) * ux - std::sin(turn) * uy;
                const double cy = std::sin(turn) * ux + std::cos(turn) * uy;
                const double r = reach + std::abs(cx) * m.w / 2 + std::abs(cy) * m.h / 2;
                const Box b{l.x + cx * r - m.w / 2, l.y + cy * r - m.h / 2, m.w, m.h};
                if (free_at(b)) {
                    best = b;
                    found = true;
                    break;
                }
            }
            if (found) break;
        }
        placed.push_back(best);
        c.text(l.markup, best.x, best.y, {}, l.size, l.colour, Face::Math, 0, true);
    }
    c.text(escape(c.tr("3-D view", "立体図")), view.x, view.y, {}, 10, kGrey);

    // --- the flattened fan: each face's angle at the vertex laid around a circle.
    std::vector<double> by_k(n.m, 0.0);
    for (std::uint32_t k = 0; k < n.m; ++k) {
        const Triangle& tri = mesh.triangles[t.contributions[n.first_contribution + k].face];
        int at = 0;
        while (at < 3 && tri[std::size_t(at)] != d.vertex) ++at;
        const glm::vec3 a = mesh.positions[tri[std::size_t((at + 1) % 3)]] - P;
        const glm::vec3 b = mesh.positions[tri[std::size_t((at + 2) % 3)]] - P;
        by_k[k] = std::acos(
            std::clamp(double(glm::dot(glm::normalize(a), glm::normalize(b))), -1.0, 1.0));
    }
    const double total = std::accumulate(by_k.begin(), by_k.end(), 0.0);
    const double fr = std::min(fan.w, fan.h) * 0.38;
    const double fx = fan.x + fan.w / 2, fy = fan.y + fan.h / 2;
    double a0 = -M_PI / 2;
    for (std::uint32_t k = 0; k < n.m; ++k) {
        const double span = by_k[k] / total * 2 * M_PI;
        const Rgb col = kFaceColours[k % 7];
        const Rgb fill{0.55 + 0.45 * col.r, 0.55 + 0.45 * col.g, 0.55 + 0.45 * col.b};
        c.polygon({fx, fy, fx + fr * std::cos(a0), fy + fr * std::sin(a0),
                   fx + fr * std::cos(a0 + span), fy + fr * std::sin(a0 + span)},
                  &fill, &kInk, 0.9, 0.7);
        const double mid = a0 + span / 2;
        c.text(math("N_" + std::to_string(k + 1)), fx + fr * 0.62 * std::cos(mid),
               fy + fr * 0.62 * std::sin(mid), {0.5, 0.5}, 10, kInk, Face::Math);
        a0 += span;
    }
    c.circle(fx, fy, 3.5, &okabe_ito::vermillion, &kWhite, 1);
    c.text(c.tr("flattened fan", "展開した扇"), fan.x + fan.w / 2, fy + fr + 8, {0.5, 0}, 10,
           kGrey);
    c.text(c.tr("(angle at the vertex scaled to 360°)", "（頂点での角度を 360° に拡大）"),
           fan.x + fan.w / 2, fy + fr + 22, {0.5, 0}, 8.5, kGrey, Face::Text, fan.w);

    // --- the numbers: each N_i, then N_v and N from the derivation.
    double y = table.y + 2;
    const double size = wide ? 10.5 : 8;
    for (std::uint32_t k = 0; k < n.m; ++k) {
        const NormalContribution& nc = t.contributions[n.first_contribution + k];
        const Rgb col = kFaceColours[k % 7];
        c.rect(table.x, y + 3, 8, 8, &col, nullptr);
        const Box b =
            c.text(math("N_" + std::to_string(k + 1) + " = " + vec_text(nc.N_i)) +
                       "  <span foreground=\"#777777\" size=\"smaller\">" +
                       c.tr("face " + std::to_string(nc.face), "面 " + std::to_string(nc.face)) +
                       "</span>",
                   table.x + 13, y, {}, size, kInk, Face::Math);
        y += b.h + 1;
    }
    y += 6;
    DerivationOptions o;
    o.local_model = false;
    // The vertex's own derivation lines: find its vertex record (any, the normal is shared).
    std::vector<DerivationLine> lines;
    for (std::uint32_t k = 0; k < t.vertices.size(); ++k)
        if (t.vertices[k].object == d.object && t.vertices[k].vertex == d.vertex) {
            lines = derive_vertex_lines(t, k, o);
            break;
        }
    // N_v and N as the derivation writes them (formula.h's table, the record's numbers).
    std::vector<std::pair<std::string, Rgb>> rows;
    for (const DerivationLine& l : lines) {
        if (l.formula == Formula::NormalAverage) {
            rows.push_back({math(l.name + " = " + l.symbolic), okabe_ito::vermillion});
            if (wide)
                for (const std::string& step : l.steps) rows.push_back({math("= " + step), kInk});
            else  // a column has no room for the m terms: their sum, as recorded
                rows.push_back({math("= " + vec_text(n.sum) + " / " + std::to_string(n.m)), kInk});
            rows.push_back({math("= " + l.value), okabe_ito::vermillion});
        } else if (l.formula == Formula::UnitNormal) {
            rows.push_back({math(l.name + " = " + l.symbolic + " = " + l.value), kInk});
        }
    }
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const bool indent = k > 0 && k + 1 < rows.size();
        const Box b =
            c.text(rows[k].first, table.x + (indent ? 22 : 0), y, {}, k == 0 ? size + 1.5 : size,
                   rows[k].second, Face::Math, table.w - (indent ? 22 : 0));
        y += b.h + 2;
    }
}

}  // namespace

Drawing prepare_averaging(const Request& r, const SceneInput& in) {
    auto d = std::make_shared<AveragingData>();
    d->in = in;
    const Scene& scene = in.scene;
    if (r.selection.view_azimuth) d->azimuth = *r.selection.view_azimuth;
    if (r.selection.view_elevation) d->elevation = *r.selection.view_elevation;
    TraceOptions to;
    to.level = TraceLevel::Triangles;
    if (r.selection.object) {
        if (*r.selection.object >= scene.objects.size())
            throw InputError(ErrorCode::BadReference, in.label,
                             "no object " + std::to_string(*r.selection.object) +
                                 ": the scene has " + std::to_string(scene.objects.size()) +
                                 " objects");
        to.object = *r.selection.object;
    }
    RenderOptions ro;
    ro.shading = ShadingMode::Gouraud;  // flat shading averages no normals
    Traced traced = render_traced(scene, ro, to);
    d->trace = std::move(traced.trace);
    const Trace& t = d->trace;
    const glm::vec3 eye = scene.camera.eye;
    // A clean fan: no two of its faces have the same normal (two halves of one flat quad
    // would show one arrow twice). The best faces the camera most; a fan with repeated normals
    // only when the scene has no clean one.
    auto clean = [&](const NormalRecord& n) {
        for (std::uint32_t i = 0; i < n.m; ++i)
            for (std::uint32_t j = i + 1; j < n.m; ++j)
                if (glm::dot(t.contributions[n.first_contribution + i].N_i,
                             t.contributions[n.first_contribution + j].N_i) > 0.9998f)
                    return false;
        return true;
    };
    std::optional<std::uint32_t> best;
    float best_score = -4;
    for (std::uint32_t k = 0; k < t.normals.size(); ++k) {
        const NormalRecord& n = t.normals[k];
        if (r.selection.object && n.object != *r.selection.object) continue;
        if (r.selection.vertex) {
            if (n.vertex == *r.selection.vertex) {
                best = k;
                break;
            }
            continue;
        }
        if (NormalOutcome(n.outcome) != NormalOutcome::Averaged || n.m < 3 || n.m > 8) continue;
        const glm::vec3 P = scene.objects[n.object].mesh.positions[n.vertex];
        const float score = glm::dot(n.unit, glm::normalize(eye - P)) + (clean(n) ? 2.0f : 0.0f);
        if (score > best_score) best_score = score, best = k;
    }
    if (r.selection.vertex && !best) {
        const std::uint32_t o = r.selection.object.value_or(0);
        throw InputError(
            ErrorCode::BadReference, in.label,
            "object " + std::to_string(o) + " has no vertex " +
                std::to_string(*r.selection.vertex) + ": it has " +
                std::to_string(o < scene.objects.size() ? scene.objects[o].mesh.positions.size()
                                                        : 0) +
                " vertices");
    }
    if (!best)
        throw InputError(ErrorCode::BadGeometry, in.label,
                         "no vertex normal is averaged in this scene (every normal is given "
                         "explicitly, or no vertex has 3 to 8 faces): the averaging figure needs "
                         "a mesh whose normals come from its faces, e.g. a sphere");
    const NormalRecord& n = t.normals[*best];
    if (NormalOutcome(n.outcome) == NormalOutcome::Explicit || n.m == 0)
        throw InputError(
            ErrorCode::BadGeometry, in.label,
            "vertex " + std::to_string(n.vertex) + " of object " + std::to_string(n.object) +
                (n.m == 0 ? " is in no face: nothing to average"
                          : " has its normal given by the scene: nothing is averaged"));
    if (n.m > 16)
        throw InputError(ErrorCode::LimitExceeded, in.label,
                         "vertex " + std::to_string(n.vertex) + " has " + std::to_string(n.m) +
                             " faces: the figure draws at most 16");
    d->record = *best;
    d->object = n.object;
    d->vertex = n.vertex;
    Drawing out;
    out.draw = [d](Canvas& c, int) { draw(c, *d); };
    return out;
}

}  // namespace shadelab::figures
