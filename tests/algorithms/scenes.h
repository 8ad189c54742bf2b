// Small scenes shared by the rasterizer and trace tests.
#pragma once

#include <cstring>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "shadelab/geometry.h"
#include "shadelab/raster.h"
#include "shadelab/scene.h"

namespace shadelab::test {

// An orthographic camera looking down −z whose view is exactly the W × H image: world
// (x, y) maps to screen (x + W/2, H/2 − y). One directional light without shadows.
inline Scene ortho_scene(int W, int H) {
    Scene s;
    s.width = W;
    s.height = H;
    s.camera.projection = Projection::Orthographic;
    s.camera.eye = {0, 0, 10};
    s.camera.target = {0, 0, 0};
    s.camera.ortho_height = float(H);
    s.camera.near = 1;
    s.camera.far = 20;
    Light light;
    light.type = LightType::Directional;
    light.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
    light.shadows = false;
    s.lights = {light};
    Material m;
    m.K_d = {0.7f, 0.5f, 0.3f};
    m.n = 5;
    s.materials = {m};
    return s;
}

inline Object triangles_object(std::vector<glm::vec3> positions, std::vector<Triangle> tris,
                               std::vector<glm::vec3> normals = {}) {
    Object o;
    o.name = "test";
    o.mesh.positions = std::move(positions);
    o.mesh.triangles = std::move(tris);
    o.mesh.normals = std::move(normals);
    return o;
}

// Screen (pixel) position → world position for ortho_scene.
inline glm::vec3 world(const Scene& s, float x, float y, float z = 0.0f) {
    return {x - float(s.width) / 2, float(s.height) / 2 - y, z};
}

// The two images hold the same colours, bit for bit.
inline bool same_colours(const Image& a, const Image& b) {
    return a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec3)) == 0;
}

// A perspective scene where every branch of the local model takes part: a point light with
// shadows and a directional one, a Schlick material with a fractional n and constant
// ambient, glass over a floor, two spheres.
inline Scene every_branch_scene() {
    Scene s = ortho_scene(120, 90);
    s.camera.projection = Projection::Perspective;
    s.camera.eye = {0, 3, 8};
    s.camera.fov_y_degrees = 40;
    s.lights[0] = Light{};  // a point light with shadows
    s.lights[0].position = {3, 8, 4};
    Material glass;
    glass.transparent = true;
    s.materials.push_back(glass);
    Object floor;
    floor.mesh = make_quad({glm::vec3(-4, -1, 4), {4, -1, 4}, {4, -1, -4}, {-4, -1, -4}}, 8);
    Object ball;
    ball.mesh = make_uv_sphere({0, 0, 0}, 1, 10, 16);
    Object pane;
    pane.mesh = make_quad({glm::vec3(-2, -1, 2), {2, -1, 2}, {2, 2, 2}, {-2, 2, 2}});
    pane.material = 1;
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = {-1, -2, -0.5f};
    sun.L_p = {0.3f, 0.3f, 0.5f};
    s.lights.push_back(sun);
    Material metal;
    metal.specular = SpecularModel::Schlick;
    metal.K_r = {0.9f, 0.6f, 0.2f};
    metal.n = 7.5f;
    metal.ambient = AmbientMode::Constant;
    s.materials.push_back(metal);
    Object bead;
    bead.mesh = make_uv_sphere({1.6f, -0.4f, 0.8f}, 0.6f, 8, 12);
    bead.material = 2;
    s.objects = {floor, ball, pane, bead};
    return s;
}

}  // namespace shadelab::test
