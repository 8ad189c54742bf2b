// Clean shadows on the shipped scenes: in every shading mode, no shadow test is isolated
// (blocked while all its neighbours on the same object are lit: the surface shadowing
// itself, "acne"); tests/algorithms/shadow_check.h says how each mode is counted. The scenes
// as shipped (only the flagship casts shadows, from a point light), the flagship at
// 640 × 480 (where the acne was first seen), and every scene with all its lights casting
// shadows.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "algorithms/shadow_check.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace {

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);

shadelab::test::ShadowCensus census(const shadelab::Scene& scene, shadelab::ShadingMode mode,
                                    int width = 0, int height = 0) {
    shadelab::RenderOptions options;
    options.shading = mode;
    options.width = width;
    options.height = height;
    shadelab::Trace trace;
    shadelab::TraceRecorder recorder(trace);
    shadelab::Image image;
    shadelab::render(scene, options, image, recorder);
    REQUIRE(!trace.header.truncated);
    return shadelab::test::census_of_shadows(scene, trace);
}

}  // namespace

TEST_CASE("No shipped scene in any mode has an isolated shadowed pixel, vertex or face",
          "[formats][shadow]") {
    const char* scenes[] = {"single_triangle", "coarse_sphere", "four_spheres", "african_head"};
    for (const char* name : scenes) {
        shadelab::Scene scene =
            shadelab::load_scene(kRoot / "lessons/scenes" / (std::string(name) + ".json"));
        for (int every = 0; every < 2; ++every) {
            if (every)
                for (shadelab::Light& l : scene.lights) l.shadows = true;
            for (auto mode : {shadelab::ShadingMode::Flat, shadelab::ShadingMode::Gouraud,
                              shadelab::ShadingMode::Phong}) {
                INFO(name << " " << shadelab::to_string(mode)
                          << (every ? ", every light casting shadows" : ", as shipped"));
                const auto c = census(scene, mode);
                INFO(c.tested << " shadow tests, " << c.blocked << " blocked, " << c.terminator
                              << " isolated on facets facing away; first isolated: " << c.first);
                CHECK(c.isolated == 0u);
                // As shipped, not even on the terminator. With every light casting shadows the
                // head's coarse mesh under its smooth normals has one such pixel in Phong and
                // one vertex in Gouraud (its own fold, 0.09 units nearer the light, hides a
                // facet turned 92.5° from it): at most 2.
                if (!every) CHECK(c.terminator == 0u);
                if (every) CHECK(c.terminator <= 2u);
                // The flagship's shadows are there (its floor and the spheres' lower halves).
                if (std::string(name) == "four_spheres") CHECK(c.blocked > c.tested / 20);
            }
        }
    }
    const shadelab::Scene flagship =
        shadelab::load_scene(kRoot / "lessons/scenes/four_spheres.json");
    for (auto mode : {shadelab::ShadingMode::Flat, shadelab::ShadingMode::Gouraud,
                      shadelab::ShadingMode::Phong}) {
        INFO("four_spheres 640x480 " << shadelab::to_string(mode));
        const auto c = census(flagship, mode, 640, 480);
        INFO(c.tested << " shadow tests, " << c.blocked << " blocked; first isolated: " << c.first);
        CHECK(c.isolated == 0u);
        CHECK(c.terminator == 0u);
    }
}
