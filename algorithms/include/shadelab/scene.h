// The scene model: plain data, as loaded from a scene file (visualizer/formats) or built
// by a test. Everything is world-space; y is up. See docs/scene-format.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "shadelab/geometry.h"
#include "shadelab/lighting.h"
#include "shadelab/normals.h"

namespace shadelab {

// The largest image side, in pixels (the scene format, the command line and the rasterizer
// all hold to it: 8192² pixels of colour and depth are 1 GB).
inline constexpr int kMaxImageSide = 8192;

enum class ShadingMode { Flat, Gouraud, Phong };
std::string_view to_string(ShadingMode m);

enum class Projection { Perspective, Orthographic };

struct Camera {
    Projection projection = Projection::Perspective;
    glm::vec3 eye{0.0f, 2.0f, 8.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fov_y_degrees = 45.0f;  // perspective: vertical field of view
    float ortho_height = 2.0f;    // orthographic: world-space height of the view
    float near = 0.1f;            // near and far clipping distances along the view axis
    float far = 100.0f;
};

enum class LightType { Point, Directional };

struct Light {
    std::string name = "light";
    LightType type = LightType::Point;
    glm::vec3 position{4.0f, 6.0f, 4.0f};    // point lights
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional: the direction the light travels
    glm::vec3 L_p{1.0f, 1.0f, 1.0f};         // intensity per channel
    bool shadows = true;                     // does this light cast shadows
};

enum class ObjectKind { Sphere, Plane, ObjFile, Triangles };
std::string_view to_string(ObjectKind k);

struct Object {
    std::string name;
    ObjectKind kind = ObjectKind::Triangles;
    Mesh mesh;                           // world-space triangles
    std::uint32_t material = 0;          // index into Scene::materials
    std::optional<ShadingMode> shading;  // overrides Scene::shading when set
    std::string source;                  // OBJ path, for summaries; else empty
};

struct Scene {
    std::string name;
    int width = 640;  // image size in pixels
    int height = 480;
    glm::vec3 background{0.0f, 0.0f, 0.0f};  // linear RGB behind everything
    Camera camera;
    ShadingMode shading = ShadingMode::Gouraud;
    NormalWeighting normal_weighting = NormalWeighting::Mean;
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Object> objects;
};

// The shading mode an object is drawn with.
inline ShadingMode shading_of(const Scene& s, const Object& o) {
    return o.shading ? *o.shading : s.shading;
}

// Total triangle and vertex counts over all objects.
std::size_t triangle_count(const Scene& s);
std::size_t vertex_count(const Scene& s);

}  // namespace shadelab
