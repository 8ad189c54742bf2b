// The meshes of the conformance cases (random_meshes.h): fixed shapes and random scenes.
#include "random_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>

#include "../scenes.h"

namespace shadelab::test::conformance {

// A fan from vertex 0 over the rim 1..n (a closed polygon), in screen coordinates of an
// orthographic scene.
Object fan_object(const Scene& s, P2 centre, const Polygon& rim, bool flip) {
    std::vector<glm::vec3> p = {world(s, float(centre.x), float(centre.y))};
    std::vector<Triangle> tris;
    for (const P2& r : rim) p.push_back(world(s, float(r.x), float(r.y)));
    const auto n = std::uint32_t(rim.size());
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % n;
        tris.push_back(flip ? Triangle{0, b, a} : Triangle{0, a, b});
    }
    return triangles_object(p, tris);
}

std::vector<std::uint32_t> iota_from(std::uint32_t first, std::uint32_t count) {
    std::vector<std::uint32_t> v(count);
    for (std::uint32_t i = 0; i < count; ++i) v[i] = first + i;
    return v;
}

// An n × n grid of quads (two triangles each, alternating diagonals) over the square of
// side `side` centred at c, rotated by `angle`; its footprint is the rotated square, whose
// corners are the vertices 0, n, (n + 1)² − 1 and n (n + 1).
Object grid_object(const Scene& s, P2 c, double side, double angle, int n) {
    std::vector<glm::vec3> p;
    const double ca = std::cos(angle), sa = std::sin(angle);
    auto at = [&](double u, double v) {  // u, v in [−1/2, 1/2]
        const double x = c.x + side * (u * ca - v * sa), y = c.y + side * (u * sa + v * ca);
        return P2(x, y);
    };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const P2 q = at(double(i) / n - 0.5, double(j) / n - 0.5);
            p.push_back(world(s, float(q.x), float(q.y)));
        }
    std::vector<Triangle> tris;
    const auto N = std::uint32_t(n + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(n); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
            const std::uint32_t a = j * N + i, b = a + 1, d = a + N, e = d + 1;
            if ((i + j) % 2 == 0) {
                tris.push_back({a, b, e});
                tris.push_back({a, e, d});
            } else {
                tris.push_back({a, b, d});
                tris.push_back({b, e, d});
            }
        }
    return triangles_object(p, tris);
}

namespace {

double uni(Rng& g, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(g);
}
int uni_int(Rng& g, int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(g);
}
double log_uni(Rng& g, double lo, double hi) {
    return std::exp(uni(g, std::log(lo), std::log(hi)));
}

// Rounds a screen point as the generator asks: not at all, to 1/16 px, to a pixel centre, or
// to a pixel centre ± 1/16.
P2 snap(Rng& g, P2 p, int mode) {
    auto r16 = [](double v) { return std::round(v * 16.0) / 16.0; };
    auto centre = [](double v) { return std::floor(v) + 0.5; };
    switch (mode) {
        case 1:
            return {r16(p.x), r16(p.y)};
        case 2:
            return {centre(p.x), centre(p.y)};
        case 3:
            return {centre(p.x) + uni_int(g, -1, 1) / 16.0, centre(p.y) + uni_int(g, -1, 1) / 16.0};
        default:
            return p;
    }
}

// Appends zero-area triangles over existing vertices (repeated indices) to a mesh.
void add_degenerates(Rng& g, Mesh& m) {
    const int count = uni_int(g, 1, 3);
    const auto n = std::uint32_t(m.positions.size());
    for (int k = 0; k < count; ++k) {
        const auto a = std::uint32_t(uni_int(g, 0, int(n) - 1)),
                   b = std::uint32_t(uni_int(g, 0, int(n) - 1));
        m.triangles.push_back(k % 2 ? Triangle{a, b, a} : Triangle{a, a, b});
    }
}

}  // namespace

void random_look(Rng& g, Scene& s) {
    const ShadingMode modes[3] = {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong};
    s.shading = modes[uni_int(g, 0, 2)];
    s.materials[0].n = float(uni(g, 1.0, 40.0));
    if (uni_int(g, 0, 4) == 0) {
        s.materials[0].transparent = true;
        s.materials[0].K_0 = 0.9f;
        s.materials[0].K_1 = 0.2f;
    }
    if (uni_int(g, 0, 1) == 0) {  // a point light well away from every vertex
        Light l;
        l.position = {float(uni(g, -30, 30)), float(uni(g, -30, 30)), float(uni(g, 25, 60))};
        l.shadows = false;
        s.lights.push_back(l);
    }
}

// An orthographic fan over a random convex polygon: `kind` 0 ordinary, 1 needles and slivers,
// 2 huge (a rim 1e4, 1e6 or 1e30 px away), 3 huge (1e7 to 1e30 px, log-uniform).
RandomCase random_fan(Rng& g, int kind) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    const int snapping = kind >= 2 ? 0 : uni_int(g, 0, 3);
    double radius = log_uni(g, 0.2, 60.0), aspect = log_uni(g, 1.0, 4.0);
    const double huge[3] = {1e4, 1e6, 1e30};
    if (kind == 1) aspect = log_uni(g, 30.0, 3000.0), radius = log_uni(g, 3.0, 80.0);
    if (kind == 2) radius = huge[uni_int(g, 0, 2)];
    if (kind == 3) radius = log_uni(g, 1e7, 1e30);
    c.far = kind >= 2 ? radius : 0.0;
    const P2 centre =
        kind >= 2 ? P2(uni(g, 5, 59), uni(g, 5, 59)) : P2(uni(g, -20, 84), uni(g, -20, 84));
    const double turn = uni(g, 0, kPi);
    Polygon pts;
    const int n = uni_int(g, 3, 16);
    for (int i = 0; i < n; ++i) {
        const double a = uni(g, 0, 2 * kPi);
        // Huge rims mix in some points at a screen-sized radius, so edges from 1e30 px reach
        // the screen.
        const double r = kind >= 2 && uni_int(g, 0, 3) == 0 ? log_uni(g, 40.0, 200.0) : radius;
        const double u = r * std::cos(a), v = r / aspect * std::sin(a);
        const P2 p = centre + P2(u * std::cos(turn) - v * std::sin(turn),
                                 u * std::sin(turn) + v * std::cos(turn));
        const P2 q = snap(g, p, snapping);
        pts.push_back({double(float(q.x)), double(float(q.y))});
    }
    const Polygon rim = convex_hull(pts);
    std::ostringstream what;
    what << "fan kind " << kind << ", snapping " << snapping << ", rim";
    for (const P2& p : rim) what << " (" << p.x << ", " << p.y << ")";
    if (rim.size() < 3) {
        // Everything collapsed onto a line (in double, from the generator's points): draw
        // them as one triangle. Its screen area need not be exactly 0 after the float
        // projection, so only "at most one hit" and the other winding are checked.
        std::vector<glm::vec3> p;
        for (const P2& q : pts) p.push_back(world(s, float(q.x), float(q.y)));
        c.scene.objects = {triangles_object(p, {{0, 1, 2}})};
        c.what = what.str() + " (collapsed)";
        return c;
    }
    // The fan's centre: a convex combination of the rim, kept well inside (1e-3 px from
    // every edge in the generator's coordinates).
    P2 inner(0.0);
    for (int attempt = 0; attempt < 8; ++attempt) {
        double total = 0.0;
        inner = P2(0.0);
        for (const P2& p : rim) {
            const double w = uni(g, 0.05, 1.0);
            inner += w * p;
            total += w;
        }
        inner /= total;
        if (attempt < 4) inner = snap(g, inner, snapping);
        inner = {double(float(inner.x)), double(float(inner.y))};
        if (classify(rim, signed_area2(rim), inner, 1e-3) == Side::In) break;
    }
    what << ", centre (" << inner.x << ", " << inner.y << ")";
    c.scene.objects = {fan_object(s, inner, rim, uni_int(g, 0, 1) == 1)};
    c.have_footprint = classify(rim, signed_area2(rim), inner, 1e-3) == Side::In;
    c.from_trace = true;
    c.outline = iota_from(1, std::uint32_t(rim.size()));
    c.what = what.str();
    return c;
}

// An orthographic grid of quads over a rotated rectangle, its inner vertices jittered by up
// to 0.2 of a cell along each side: every quad stays convex (a corner would have to move 0.5
// of a cell's diagonal to reach the line through its two neighbours), so either diagonal
// splits it into two triangles that do not overlap. (At 0.3 a quad can fold: the first
// version of this test found its own triple hits that way, not the rasterizer's.)
RandomCase random_grid(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    const int nx = uni_int(g, 1, 6), ny = uni_int(g, 1, 6);
    const double w = log_uni(g, 1.0, 90.0), h = log_uni(g, 0.5, 90.0), turn = uni(g, 0, kPi);
    const P2 centre(uni(g, -10, 74), uni(g, -10, 74));
    const P2 ex(std::cos(turn), std::sin(turn)), ey(-std::sin(turn), std::cos(turn));
    std::vector<glm::vec3> p;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            double u = double(i) / nx - 0.5, v = double(j) / ny - 0.5;
            if (i > 0 && i < nx) u += uni(g, -0.2, 0.2) / nx;
            if (j > 0 && j < ny) v += uni(g, -0.2, 0.2) / ny;
            const P2 q = centre + (u * w) * ex + (v * h) * ey;
            p.push_back(world(s, float(q.x), float(q.y)));
        }
    std::vector<Triangle> tris;
    const auto N = std::uint32_t(nx + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(ny); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(nx); ++i) {
            const std::uint32_t a = j * N + i, b = a + 1, d = a + N, e = d + 1;
            if (uni_int(g, 0, 1)) {
                tris.push_back({a, b, e});
                tris.push_back({a, e, d});
            } else {
                tris.push_back({a, b, d});
                tris.push_back({b, e, d});
            }
        }
    c.scene.objects = {triangles_object(p, tris)};
    // The rectangle's sides are straight only up to the float rounding of the vertices
    // along them (1e-5 px here), well inside the tolerance.
    c.have_footprint = true;
    c.from_trace = true;
    c.outline = {0, N - 1, N * std::uint32_t(ny + 1) - 1, N * std::uint32_t(ny)};
    std::ostringstream what;
    what << "grid " << nx << " x " << ny << ", " << w << " x " << h << " px, turned " << turn
         << ", centre (" << centre.x << ", " << centre.y << ")";
    c.what = what.str();
    return c;
}

// A perspective fan over a planar convex polygon that may cross the near plane.
RandomCase random_perspective(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    Camera& cam = c.scene.camera;
    cam.projection = Projection::Perspective;
    cam.eye = {0, 0, 0};
    cam.target = {0, 0, -1};
    cam.up = {0, 1, 0};
    cam.fov_y_degrees = float(uni(g, 40, 100));
    cam.near = float(log_uni(g, 0.05, 1.0));
    cam.far = 100;
    const double radius = log_uni(g, 0.3, 8.0), aspect = log_uni(g, 1.0, 20.0);
    // Anywhere from behind the eye to 6 in front, or (half the time) centred on the near
    // plane, so that most such polygons cross it.
    const double z =
        uni_int(g, 0, 1) ? uni(g, -6, 1) : -double(cam.near) + uni(g, -0.5, 0.5) * radius;
    const glm::dvec3 centre(uni(g, -2, 2), uni(g, -2, 2), z);
    glm::dvec3 nrm = glm::normalize(glm::dvec3(uni(g, -1, 1), uni(g, -1, 1), uni(g, -1, 1)));
    const glm::dvec3 e1 = glm::normalize(glm::cross(nrm, glm::dvec3(0.31, 0.77, -0.55)));
    const glm::dvec3 e2 = glm::cross(nrm, e1);
    const int n = uni_int(g, 3, 12);
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(uni(g, 0, 2 * kPi));
    std::sort(angles.begin(), angles.end());
    // A convex polygon: points of an ellipse in increasing angle (the largest gap may exceed
    // π; the fan's centre is then the vertices' mean, still inside).
    std::vector<glm::dvec3> rim;
    for (double a : angles) {
        const glm::dvec3 q =
            centre + radius * std::cos(a) * e1 + radius / aspect * std::sin(a) * e2;
        rim.push_back(glm::dvec3(glm::vec3(q)));  // as the mesh holds it, in float
    }
    glm::dvec3 inner(0.0);
    for (const glm::dvec3& q : rim) inner += q;
    inner = glm::dvec3(glm::vec3(inner / double(n)));
    std::vector<glm::vec3> p = {glm::vec3(inner)};
    for (const glm::dvec3& q : rim) p.push_back(glm::vec3(q));
    std::vector<Triangle> tris;
    const bool flip = uni_int(g, 0, 1) == 1;
    for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % std::uint32_t(n);
        tris.push_back(flip ? Triangle{0, b, a} : Triangle{0, a, b});
    }
    c.scene.objects = {triangles_object(p, tris)};
    int behind = 0;
    for (const glm::vec3& q : p) behind += q.z > -cam.near ? 1 : 0;
    c.straddles = behind > 0 && behind < int(p.size());
    // Three or more distinct angles make a proper polygon; the ellipse may still be seen
    // edge on, which the footprint then is too (zero area: nothing drawn but ties).
    c.footprint = perspective_footprint(rim, double(cam.near), double(cam.fov_y_degrees), 64);
    c.have_footprint = std::abs(signed_area2(c.footprint)) > 1e-3;
    c.per_px = 1e-5;
    std::ostringstream what;
    what << "perspective fan, fov " << cam.fov_y_degrees << ", near " << cam.near << ", centre ("
         << centre.x << ", " << centre.y << ", " << centre.z << "), normal (" << nrm.x << ", "
         << nrm.y << ", " << nrm.z << "), radius " << radius << ", aspect " << aspect << ", " << n
         << " sides";
    c.what = what.str();
    return c;
}

// Zero-area triangles only: coincident points and points on one line, all on the 1/16 px
// grid so that their screen positions and area are exact (area 0, nothing drawn).
RandomCase random_degenerate(Rng& g) {
    RandomCase c;
    c.scene = ortho_scene(64, 64);
    const Scene& s = c.scene;
    std::vector<glm::vec3> p;
    std::vector<Triangle> tris;
    const int count = uni_int(g, 1, 6);
    for (int k = 0; k < count; ++k) {
        const P2 a(uni_int(g, -160, 1184) / 16.0, uni_int(g, -160, 1184) / 16.0);
        const P2 d(uni_int(g, -64, 64) / 16.0, uni_int(g, -64, 64) / 16.0);
        const int form = uni_int(g, 0, 2);
        const P2 b = form == 0 ? a : a + double(uni_int(g, 1, 7)) * d;
        const P2 e = form == 1 ? b : a + double(uni_int(g, -7, 7)) * d;
        const auto base = std::uint32_t(p.size());
        for (const P2& q : {a, b, e}) p.push_back(world(s, float(q.x), float(q.y)));
        tris.push_back({base, base + 1, base + 2});
    }
    c.scene.objects = {triangles_object(p, tris)};
    c.nothing = true;
    c.what = "degenerate triangles";
    return c;
}

// A scene the checks must refuse with InputError.
RandomCase random_invalid(Rng& g) {
    RandomCase c = random_fan(g, 0);
    Mesh& m = c.scene.objects[0].mesh;
    const float bad[3] = {std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()};
    const int form = uni_int(g, 0, 5);
    const std::size_t v = std::size_t(uni_int(g, 0, int(m.positions.size()) - 1));
    if (form == 0) m.positions[v][uni_int(g, 0, 2)] = bad[uni_int(g, 0, 2)];
    if (form == 1) m.triangles.back()[uni_int(g, 0, 2)] = std::uint32_t(m.positions.size());
    if (form == 2) m.normals.assign(m.positions.size() + 1, glm::vec3(0, 0, 1));
    if (form == 3) {
        m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
        m.normals[v] = glm::vec3(0.0f);
    }
    if (form == 4) c.scene.objects[0].material = 5;
    if (form == 5) {  // finite, but x · cot(fov/2) = 3e38 · 2.7 overflows: projects to inf
        c.scene.camera.projection = Projection::Perspective;
        c.scene.camera.fov_y_degrees = 40;
        m.positions[v] = {3.0e38f, 0.0f, 0.0f};
    }
    c.reject = true;
    c.what = "invalid form " + std::to_string(form) + " (" + c.what + ")";
    return c;
}

RandomCase random_case(Rng& g, int i) {
    RandomCase c;
    switch (i % 10) {
        case 0:
        case 1:
            c = random_fan(g, 0);
            break;
        case 2:
        case 3:
            c = random_fan(g, 1);
            break;
        case 4:
            c = random_fan(g, 2);
            break;
        case 5:
        case 6:
            c = random_grid(g);
            break;
        case 7:
        case 8:
            c = random_perspective(g);
            break;
        default:
            c = i % 20 == 9 ? random_degenerate(g) : random_invalid(g);
            break;
    }
    random_look(g, c.scene);
    if (!c.reject && !c.nothing && uni_int(g, 0, 3) == 0) {
        add_degenerates(g, c.scene.objects[0].mesh);
        c.what += ", with zero-area triangles";
    }
    return c;
}

Scene flipped(Scene s) {
    for (Object& o : s.objects)
        for (Triangle& t : o.mesh.triangles) std::swap(t[1], t[2]);
    return s;
}

std::uint64_t seed_of_run() {
    if (const char* env = std::getenv("SHADELAB_SEED")) return std::strtoull(env, nullptr, 0);
    return 20261216;
}

}  // namespace shadelab::test::conformance
