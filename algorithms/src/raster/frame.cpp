// The frame set-up: the camera as matrices (world → clip → screen: pixels, y down, origin
// top-left), and the checks that make a scene drawable.
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "internal.h"
#include "shadelab/error.h"

namespace shadelab::detail {

Frame make_frame(const Camera& c, int width, int height) {
    const glm::vec3 dir = c.target - c.eye;
    if (!finite(c.eye) || !finite(c.target) || !finite(c.up) || glm::length(dir) == 0.0f)
        throw InputError(ErrorCode::OutOfRange, "camera",
                         "eye and target must be finite and distinct");
    if (glm::length(glm::cross(dir, c.up)) <= 1e-6f * glm::length(dir) * glm::length(c.up))
        throw InputError(ErrorCode::OutOfRange, "camera/up",
                         "must not be parallel to the view direction");
    if (!(c.near > 0.0f) || !(c.far > c.near) || !std::isfinite(c.far))
        throw InputError(ErrorCode::OutOfRange, "camera", "expected 0 < near < far");
    Frame f;
    f.eye = c.eye;
    f.forward = glm::normalize(dir);
    f.orthographic = c.projection == Projection::Orthographic;
    f.width = width;
    f.height = height;
    const float aspect = float(width) / float(height);
    glm::mat4 proj;
    if (f.orthographic) {
        if (!(c.ortho_height > 0.0f))
            throw InputError(ErrorCode::OutOfRange, "camera/ortho_height", "expected > 0");
        const float h = c.ortho_height / 2.0f;
        proj = glm::ortho(-h * aspect, h * aspect, -h, h, c.near, c.far);
    } else {
        if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
            throw InputError(ErrorCode::OutOfRange, "camera/fov_y_degrees",
                             "expected 0 < fov < 180");
        proj = glm::perspective(glm::radians(c.fov_y_degrees), aspect, c.near, c.far);
    }
    f.view_proj = proj * glm::lookAt(c.eye, c.target, c.up);
    return f;
}

void check_scene(const Scene& scene, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw InputError(ErrorCode::LimitExceeded, "image",
                         "size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
    if (scene.lights.size() > kMaxLights)
        throw InputError(ErrorCode::LimitExceeded, "lights",
                         std::to_string(scene.lights.size()) + " lights; at most " +
                             std::to_string(kMaxLights) + " are supported");
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const bool bad_dir = l.type == LightType::Directional && glm::length(l.direction) == 0.0f;
        if (!finite(l.position) || !finite(l.direction) || !finite(l.L_p) || bad_dir)
            throw InputError(ErrorCode::OutOfRange, "lights/" + std::to_string(i),
                             "position, direction and L_p must be finite (direction non-zero)");
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const std::string place = "objects/" + std::to_string(i) + " (" + o.name + ")";
        if (o.material >= scene.materials.size())
            throw InputError(ErrorCode::BadReference, place,
                             "material " + std::to_string(o.material) + " does not exist");
        validate_mesh(o.mesh, place);
    }
}

}  // namespace shadelab::detail
