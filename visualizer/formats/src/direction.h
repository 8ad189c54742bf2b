// Directions read from files, made safe for float arithmetic (internal to formats).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace shadelab::formats {

// A non-zero, finite vector whose float length overflows ([0, 0, 3e38]: 9e76 is infinite
// as a float) or underflows ([1e-30, 0, 0]: 1e-60 is 0) would normalise to NaN or to the
// zero vector. Divided by its largest component it keeps its direction and gets a length in
// [1, √3]. Any other vector, including one that normalises well, is returned unchanged, so
// that ordinary files load bit for bit as written.
inline glm::vec3 scaled_direction(glm::vec3 v) {
    const float length = glm::length(v);
    if (std::isfinite(length) && length > 1e-18f) return v;
    const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > 0.0f) || !std::isfinite(largest)) return v;
    return v / largest;
}

}  // namespace shadelab::formats
