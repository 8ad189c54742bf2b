// Clean shadows: no acne (a surface shadowing itself) under grazing light, from directional
// and point lights, with the normal offset and depth bias fitted to the map's texels; shadows
// that still touch what casts them (no peter-panning beyond 2 pixels); and shadows that a
// large floor no longer loses, as the map is fitted to what the view sees.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/trigonometric.hpp>

#include "algorithms/scenes.h"
#include "algorithms/shadow_check.h"
#include "shadelab/geometry.h"
#include "shadelab/raster.h"
#include "shadelab/trace.h"

using namespace shadelab;
using namespace shadelab::test;

namespace {

// Looking straight down on the floor y = 0 through an orthographic camera over
// x, z ∈ [−4, 4]: 160 × 160 pixels, 20 per unit. Up is −z, so screen right is +x and screen
// down is +z: world (x, 0, z) shows at pixel ((x + 4) · 20, (z + 4) · 20).
Scene top_down(float floor_half) {
    Scene s = ortho_scene(160, 160);
    s.camera.eye = {0, 10, 0};
    s.camera.target = {0, 0, 0};
    s.camera.up = {0, 0, -1};
    s.camera.ortho_height = 8;
    s.camera.near = 1;
    s.camera.far = 20;
    const float h = floor_half;
    Object floor;
    floor.name = "floor";
    floor.mesh = make_quad({glm::vec3(-h, 0, h), {h, 0, h}, {h, 0, -h}, {-h, 0, -h}}, 8);
    s.objects = {floor};
    return s;
}

Light directional(glm::vec3 direction) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(direction);
    l.shadows = true;
    return l;
}

struct Shot {
    Trace trace;
    PixelIndex index;
    ShadowCensus census;
};

Shot shoot(const Scene& s, ShadingMode mode, const RenderOptions& base = {}) {
    RenderOptions o = base;
    o.shading = mode;
    Shot shot;
    TraceRecorder rec(shot.trace);
    Image img;
    render(s, o, img, rec);
    shot.index = make_pixel_index(shot.trace);
    shot.census = census_of_shadows(s, shot.trace);
    return shot;
}

// The shadow test of light 0 at the pixel that shows at (x, y) (Phong).
ShadowResult shadow_at(const Shot& shot, int x, int y) {
    const auto hits = seek_pixel(shot.trace, shot.index, x, y);
    REQUIRE(!hits.empty());
    const PixelPlace at = locate_pixel(shot.trace, hits.back());
    REQUIRE(at.lighting != kNone);
    return ShadowResult(shot.trace.light_terms[first_light_term(shot.trace, at.lighting)].shadow);
}

}  // namespace

TEST_CASE("A plane under grazing light does not shadow itself", "[raster][shadow]") {
    // Light 85° from the floor's normal: across one texel the floor's depth changes by
    // tan 85° = 11.4 texels, so a plain depth comparison shadows about half the floor.
    Scene s = top_down(4);
    s.lights = {directional({std::sin(glm::radians(85.0f)), -std::cos(glm::radians(85.0f)), 0})};
    const Shot clean = shoot(s, ShadingMode::Phong);
    CHECK(clean.census.tested == 160u * 160u);  // every pixel is floor, facing the light
    CHECK(clean.census.blocked == 0u);
    // Without the offsets the same render is full of acne: the test sees it.
    RenderOptions bare;
    bare.shadow_bias = 0.0f;
    bare.shadow_normal_offset = 0.0f;
    const Shot acne = shoot(s, ShadingMode::Phong, bare);
    CHECK(acne.census.blocked > 160u * 160u / 10u);

    // A point light half a unit up, a unit beyond the floor's edge: from 63° off the normal
    // at the near edge (tan θ = 1/0.5) to 87° at the far one (tan θ = 9/0.5).
    s.lights = {Light{}};
    s.lights[0].position = {-5, 0.5f, 0};
    for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
        INFO(to_string(mode));
        const Shot lamp = shoot(s, mode);
        CHECK(lamp.census.tested > 0u);
        CHECK(lamp.census.blocked == 0u);
    }
}

TEST_CASE("Spheres under grazing light: shadows without isolated shadowed samples",
          "[raster][shadow]") {
    // A sphere resting on the floor, lit 80° from the vertical: a long shadow, and the
    // sphere's terminator where its interpolated normals graze the light.
    Scene s = top_down(4);
    Object ball;
    ball.name = "ball";
    ball.mesh = make_uv_sphere({-1.5f, 1.0f, 0.5f}, 1.0f, 24, 48);
    s.objects.push_back(ball);
    const glm::vec3 grazing{std::sin(glm::radians(80.0f)), -std::cos(glm::radians(80.0f)), 0.3f};
    Light lamp;
    lamp.position = {-6, 1.5f, -1};
    for (const Light& light : {directional(grazing), lamp}) {
        s.lights = {light};
        for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
            INFO(to_string(mode) << (light.type == LightType::Point ? " point" : " directional"));
            const Shot shot = shoot(s, mode);
            CHECK(shot.census.blocked > 0u);  // the shadow is there
            INFO(shot.census.first);
            CHECK(shot.census.isolated == 0u);
            CHECK(shot.census.terminator == 0u);
        }
        // A constant bias of one texel without the normal offset leaves isolated shadowed
        // pixels where the grazing light meets the sphere and the floor: the census sees them.
        RenderOptions bias_only;
        bias_only.shadow_normal_offset = 0.0f;
        bias_only.shadow_bias = 1.0f;
        CHECK(shoot(s, ShadingMode::Phong, bias_only).census.isolated > 0u);
    }
}

TEST_CASE("A box's shadow touches the box: no peter-panning beyond 2 pixels", "[raster][shadow]") {
    // The cube x, z ∈ [−1, 1], y ∈ [0, 2] stands on the floor; the light travels along
    // (1, −1, 0)/√2, so the box's right side (x = 1) shadows the floor from x = 1 to
    // x = 1 + 2 = 3 (its top edge, 2 high, at 45°) for z ∈ [−1, 1]: pixels 100..140 across,
    // rows 60..100. The map is fitted to the view (8 × 8 units of floor, 2 high; across the
    // light 8.0 × 7.07 units) at one texel per pixel: 161 texels of 0.0497 units. The normal
    // offset (1.5 · 0.0497 · sin 45° = 0.053, straight up) and the bias (0.5 texel) move
    // the far edge in by 0.053 + 0.025·√2 ≈ 0.09 units (1.8 px) at most, and the contact
    // by the texel straddling the corner (0.0497·√2 ≈ 0.07 units, 1.4 px): N = 2 px.
    Scene s = top_down(4);
    Object box;
    box.name = "box";
    box.mesh = make_cube({0, 1, 0}, 2);
    s.objects.push_back(box);
    s.lights = {directional({1, -1, 0})};
    const Shot shot = shoot(s, ShadingMode::Phong);
    constexpr int N = 2;
    for (int y = 60 + N; y < 100 - N; ++y) {
        INFO("row " << y);
        for (int x = 100; x < 160; ++x) {
            const ShadowResult r = shadow_at(shot, x, y);
            INFO("pixel " << x);
            if (x >= 100 + N && x < 140 - N) CHECK(r == ShadowResult::Blocked);
            if (x >= 140 + N) CHECK(r == ShadowResult::Lit);
        }
    }
    // And the first column right of the box is in shadow on every row of the contact: the
    // shadow starts at the box.
    std::size_t touching = 0;
    for (int y = 60 + N; y < 100 - N; ++y)
        touching += shadow_at(shot, 100, y) == ShadowResult::Blocked ? 1u : 0u;
    CHECK(touching == std::size_t(100 - 60 - 2 * N));
    CHECK(shot.census.isolated == 0u);
}

TEST_CASE("A floor 2000 units wide keeps the shadow of a sphere on it", "[raster][shadow]") {
    // The sphere of radius 1 at (0, 1, 0) rests on the floor; the light travels along
    // (1, −1, 0)/√2, so its shadow is the ellipse centred (1, 0, 0) with half-axes √2 along
    // x and 1 along z. The sphere hides x < 1 of it; x = 2 (pixel (120, 80)) is in it,
    // x = 3 (pixel (140, 80)) is past it; at x = 2 it spans |z| < √0.5 = 0.71: (2, 0, 0.5)
    // (pixel (120, 90)) is in it, (2, 0, 1) (pixel (120, 100)) outside. A map over the whole floor
    // would give texels of 2.8 units, larger than the sphere: fitted to the 8 × 8 units the view
    // sees, they are 0.05.
    for (float half : {4.0f, 1000.0f}) {
        INFO("floor half-width " << half);
        Scene s = top_down(half);
        Object ball;
        ball.name = "ball";
        ball.mesh = make_uv_sphere({0, 1, 0}, 1, 24, 48);
        s.objects.push_back(ball);
        s.lights = {directional({1, -1, 0})};
        const Shot shot = shoot(s, ShadingMode::Phong);
        CHECK(shadow_at(shot, 120, 80) == ShadowResult::Blocked);
        CHECK(shadow_at(shot, 120, 90) == ShadowResult::Blocked);
        CHECK(shadow_at(shot, 140, 80) == ShadowResult::Lit);
        CHECK(shadow_at(shot, 120, 100) == ShadowResult::Lit);
        CHECK(shot.census.isolated == 0u);
    }
}
