// A surface's parameters for the local illumination model (docs/lecture.md §4.3), as types
// only: what the local model (lighting.h) reads, and the part of the exercises' contract an
// ambient step takes.
#pragma once

#include <string>

#include <glm/vec3.hpp>

namespace shadelab {

enum class SpecularModel {
    Constant,  // K_r is a constant per channel
    Schlick,   // K_r(θ) = K_r0 + (1 − K_r0)(1 − cos θ)^5, K_r0 = K_r at normal incidence
};
enum class AmbientMode {
    Fraction,  // L_c = fraction · (L_d + L_r) at the same point (the slide: 1/10)
    Constant,  // L_c = a given constant per channel
};

// Surface parameters. The defaults are the lecture's: ambient 1/10, n within 0–10.
struct Material {
    std::string name = "default";
    glm::vec3 K_d{0.8f, 0.8f, 0.8f};  // diffuse coefficient per channel, [0, 1]
    SpecularModel specular = SpecularModel::Constant;
    glm::vec3 K_r{0.5f, 0.5f, 0.5f};  // Constant: K_r. Schlick: K_r at θ = 0. [0, 1]
    float n = 10.0f;                  // specular exponent, >= 0 ("0–10, larger is sharper")
    AmbientMode ambient = AmbientMode::Fraction;
    float ambient_fraction = 0.1f;                    // the slide's 1/10
    glm::vec3 ambient_constant{0.05f, 0.05f, 0.05f};  // L_c in Constant mode
    bool transparent = false;                         // when false, L_t = 0 and K_t is not used
    float K_0 = 0.9f;  // K_t at β = 0 (background weight head-on), [0, 1]
    float K_1 = 0.2f;  // K_t at β = 90°, [0, 1]
    float p = 2.0f;    // transparency-strength constant, >= 0
};

}  // namespace shadelab
