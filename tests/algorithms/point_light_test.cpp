// A point light exactly on a surface point (a lamp on a sphere's pole vertex) has no
// direction L = (position − P)/|position − P|: the rasterizer takes it as head-on, L = N,
// in every mode and on every path, and nothing in the image or the trace becomes NaN.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "scenes.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

using namespace shadelab;

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A sphere of radius 1 at the origin seen from the side, its north pole (0, 1, 0) a single
// shared vertex, with a shadow-casting point light exactly there.
Scene lamp_on_the_pole() {
    Scene s = test::every_branch_scene();
    Object ball;
    ball.mesh = make_uv_sphere({0, 0, 0}, 1, 8, 12);
    s.objects = {ball};
    s.lights.resize(1);
    s.lights[0].type = LightType::Point;
    s.lights[0].position = {0, 1, 0};
    s.lights[0].shadows = true;
    return s;
}

}  // namespace

TEST_CASE("A point light on a vertex lights it head-on and puts no NaN anywhere",
          "[raster][lighting][edge-cases]") {
    const Scene scene = lamp_on_the_pole();
    REQUIRE(scene.objects[0].mesh.positions[0] == glm::vec3(0, 1, 0));  // the pole is vertex 0
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        INFO(to_string(mode));
        RenderOptions options;
        options.shading = mode;
        Image plain;
        render(scene, options, plain);
        Trace trace;
        TraceRecorder recorder(trace);
        Image traced;
        render(scene, options, traced, recorder);
        std::size_t drawn = 0;
        for (std::size_t i = 0; i < plain.color.size(); ++i) {
            CHECK(finite(plain.color[i]));
            if (std::isfinite(plain.depth[i])) ++drawn;
        }
        CHECK(drawn > 500);  // the sphere covers a good part of the 120 × 90 view
        CHECK(test::same_colours(plain, traced));
        for (const LightTermRecord& t : trace.light_terms) {
            CHECK(finite(t.L));
            CHECK(std::isfinite(t.cos_theta));
            CHECK(finite(t.L_d));
        }
        for (const PixelRecord& p : trace.pixels) CHECK(finite(p.I_p));
        if (mode == ShadingMode::Gouraud) {
            // The pole's lighting: L = N = (0, 1, 0) (its averaged normal points straight up,
            // by symmetry), so cos θ = N·N = 1 and L_d = K_d · L_p · 1 = K_d.
            const VertexRecord& pole = trace.vertices[0];
            REQUIRE(pole.vertex == 0);
            REQUIRE(pole.lighting != kNone);
            const LightTermRecord& t = trace.light_terms[first_light_term(trace, pole.lighting)];
            CHECK(t.L == pole.N);
            CHECK_THAT(t.cos_theta, Catch::Matchers::WithinAbs(1.0, 1e-6));
            CHECK_THAT(t.L_d.r, Catch::Matchers::WithinAbs(scene.materials[0].K_d.r, 1e-6));
        }
    }
}
