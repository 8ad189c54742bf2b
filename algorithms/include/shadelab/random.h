// A small random-number generator whose numbers are the same on every platform and standard
// library (std::uniform_real_distribution's are not): splitmix64, for the path tracer's
// samples and the lessons' random question parameters, both reproducible from a seed.
#pragma once

#include <cstdint>

namespace shadelab {

struct SplitMix64 {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // [0, 1), on a grid of 2^-24: every value is exact as a float.
    float uniform() { return float(next() >> 40) / float(1u << 24); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
};

}  // namespace shadelab
