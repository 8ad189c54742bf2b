// The Monte Carlo estimate of the rendering equation (path_trace.h) against analytic cases.
#include <catch2/catch.hpp>

#include <cmath>

#include "shadelab/path_trace.h"

namespace {

using namespace shadelab;

// Inside a closed sphere every surface emits ε and reflects ρ: L = ε + ρ L, so L = ε / (1 − ρ)
// (the "furnace"). With B bounces and no Russian roulette every path returns the same
//   ε (1 + ρ + … + ρ^B) = ε (1 − ρ^(B+1)) / (1 − ρ),
// with ε = 0.2, ρ = 0.5: B = 3 gives 0.2 · 0.9375 / 0.5 = 0.375, B = 40 gives 0.4.
Scene furnace() {
    Scene s;
    s.width = 16;
    s.height = 12;
    s.camera.eye = glm::vec3(0.0f);
    s.camera.target = glm::vec3(0.0f, 0.0f, -1.0f);
    Material m;
    m.K_d = glm::vec3(0.5f);
    s.materials = {m};
    Object o;
    o.kind = ObjectKind::Sphere;
    o.mesh = make_uv_sphere(glm::vec3(0.0f), 1.0f, 12, 16);
    s.objects = {o};
    return s;
}

TEST_CASE("path trace: a closed furnace of albedo rho converges to E / (1 - rho)", "[path]") {
    for (const auto& [bounces, expected] : {std::pair{3, 0.375}, std::pair{40, 0.4}}) {
        PathTraceOptions o;
        o.bounces = bounces;
        o.emission = glm::vec3(0.2f);
        const Scene scene = furnace();
        PathTracer tracer(scene, o);
        tracer.add_samples(4);
        const Image image = tracer.image();
        double sum = 0.0, worst = 0.0;
        for (const glm::vec3& c : image.color) {
            sum += c.x;
            worst = std::max(worst, std::fabs(double(c.x) - expected));
        }
        INFO("bounces " << bounces);
        CHECK(sum / double(image.color.size()) == Approx(expected).margin(1e-4));
        CHECK(worst < 1e-3);  // no variance: every path is the same sum
        CHECK(tracer.stats().rays == std::uint64_t(16 * 12 * 4) * std::uint64_t(bounces + 1));
    }
}

TEST_CASE("path trace: a plane that sees nothing else gets exactly the local model's L_d",
          "[path]") {
    // A floor (normal +y) under a directional light travelling (0, −1, −1)/√2, seen from
    // above: L = (0, 1, 1)/√2, cos θ = 0.70711, L_d = K_d · L_p · cos θ = 0.6 · 0.70711 =
    // 0.42426. Every bounce leaves upwards into the empty sky: no interreflection.
    Scene s;
    s.width = 8;
    s.height = 8;
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = glm::vec3(0.0f, 5.0f, 0.0f);
    s.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    s.camera.ortho_height = 1.0f;
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(glm::vec3(0.0f, -1.0f, -1.0f));
    s.lights = {l};
    Material m;
    m.K_d = glm::vec3(0.6f);
    s.materials = {m};
    Object o;
    o.kind = ObjectKind::Plane;
    o.mesh = make_quad(
        {glm::vec3(-2, 0, 2), glm::vec3(2, 0, 2), glm::vec3(2, 0, -2), glm::vec3(-2, 0, -2)});
    s.objects = {o};
    PathTraceOptions opt;
    opt.bounces = 3;
    PathTracer tracer(s, opt);
    tracer.add_samples(2);
    for (const glm::vec3& c : tracer.image().color) CHECK(c.x == Approx(0.42426).margin(1e-4));
}

TEST_CASE("path trace: deterministic from the seed, whatever the passes", "[path]") {
    // Two spheres in the furnace's light-less dark, lit by one point light: the estimate
    // varies per sample, so equal images mean equal random numbers.
    Scene s = furnace();
    s.camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
    s.camera.target = glm::vec3(0.0f);
    Light l;
    l.position = glm::vec3(3.0f, 3.0f, 3.0f);
    s.lights = {l};
    Object o = s.objects[0];
    o.mesh = make_uv_sphere(glm::vec3(0.0f, -1.6f, 0.0f), 0.6f, 8, 12);
    s.objects.push_back(o);
    PathTraceOptions opt;
    opt.seed = 9;
    PathTracer a(s, opt), b(s, opt);
    a.add_samples(4);
    b.add_samples(1);
    b.add_samples(3);
    CHECK(a.image().color == b.image().color);
    opt.seed = 10;
    PathTracer c(s, opt);
    c.add_samples(4);
    CHECK(c.image().color != a.image().color);
}

}  // namespace
