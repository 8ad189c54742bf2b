// Both cores: an untraced render drawn by several threads (the geometry done once, then bands
// of rows taken by the threads as they finish the last) gives the image of one thread bit for
// bit (colour and depth) and the same counts, for every shipped scene in every mode, with
// shadows (glass included).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shadelab/formats/scene_file.h"
#include "shadelab/raster.h"

namespace {

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);

bool same_bits(const shadelab::Image& a, const shadelab::Image& b) {
    return a.width == b.width && a.height == b.height && a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec3)) == 0 &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("Every shipped scene and mode renders the same bits on 1, 2, 3 and 8 threads",
          "[formats][threads]") {
    const char* scenes[] = {"single_triangle", "coarse_sphere", "four_spheres", "african_head",
                            "glass_sphere",    "lit_sphere",    "normal_fan"};
    for (const char* name : scenes) {
        shadelab::Scene scene =
            shadelab::load_scene(kRoot / "lessons/scenes" / (std::string(name) + ".json"));
        for (shadelab::Light& l : scene.lights) l.shadows = true;  // the maps drawn in parallel
        // The scene's own modes (the last case below) mixed: object k in mode k mod 3.
        for (std::size_t k = 0; k < scene.objects.size(); ++k)
            scene.objects[k].shading = shadelab::ShadingMode(k % 3);
        // Each mode for every object, then each object's own (objects of different modes in
        // one band: Phong lanes lit before the next object's pixels).
        for (auto mode : {std::optional(shadelab::ShadingMode::Flat),
                          std::optional(shadelab::ShadingMode::Gouraud),
                          std::optional(shadelab::ShadingMode::Phong),
                          std::optional<shadelab::ShadingMode>()}) {
            shadelab::RenderOptions options;
            options.shading = mode;
            options.threads = 1;  // (0 would be one per core)
            shadelab::Image one;
            const shadelab::RenderStats s1 = shadelab::render(scene, options, one);
            for (int threads : {2, 3, 8}) {
                INFO(name << " " << (mode ? shadelab::to_string(*mode) : "(mixed modes)") << ", "
                          << threads << " threads");
                options.threads = threads;
                shadelab::Image many;
                const shadelab::RenderStats sn = shadelab::render(scene, options, many);
                CHECK(same_bits(one, many));
                // As many as asked, up to one per 8 rows (the single triangle's 36 rows: 5);
                // every scene here has 4 pixels a triangle or more.
                CHECK(sn.threads == std::min(threads, (many.height + 7) / 8));
                CHECK(sn.triangles_in == s1.triangles_in);
                CHECK(sn.triangles_drawn == s1.triangles_drawn);
                CHECK(sn.triangles_skipped == s1.triangles_skipped);
                CHECK(sn.clipped == s1.clipped);
                CHECK(sn.scanlines == s1.scanlines);
                CHECK(sn.pixels_tested == s1.pixels_tested);
                CHECK(sn.pixels_written == s1.pixels_written);
                CHECK(sn.lighting_evaluations == s1.lighting_evaluations);
            }
        }
    }
}

TEST_CASE("Progress on several threads rises to 1, from the calling thread", "[formats][threads]") {
    const shadelab::Scene scene = shadelab::load_scene(kRoot / "lessons/scenes/four_spheres.json");
    for (int threads : {1, 2, 3}) {
        INFO(threads << " threads");
        shadelab::RenderOptions options;
        options.threads = threads;
        std::vector<float> seen;
        const std::thread::id caller = std::this_thread::get_id();
        bool elsewhere = false;
        options.progress = [&](float p) {
            seen.push_back(p);
            elsewhere = elsewhere || std::this_thread::get_id() != caller;
        };
        shadelab::Image image;
        shadelab::render(scene, options, image);
        REQUIRE(!seen.empty());
        CHECK(seen.back() == 1.0f);
        CHECK(std::is_sorted(seen.begin(), seen.end()));
        CHECK(!elsewhere);
    }
}
