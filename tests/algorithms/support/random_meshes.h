// The meshes of the conformance cases: fans and grids in screen coordinates of an orthographic
// scene, and random scenes (fans, needles and slivers, rims up to 1e30 px away, jittered
// grids, perspective fans across the near plane, zero-area and invalid meshes), each with
// what it must give.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "conformance_oracle.h"

namespace shadelab::test::conformance {

// --- shapes ----------------------------------------------------------------------------------
// A fan from vertex 0 (at `centre`) over the rim 1..n, in screen coordinates of `s`.
Object fan_object(const Scene& s, P2 centre, const Polygon& rim, bool flip = false);
std::vector<std::uint32_t> iota_from(std::uint32_t first, std::uint32_t count);
// An n × n grid of quads over the square of side `side` centred at c, rotated by `angle`.
Object grid_object(const Scene& s, P2 c, double side, double angle, int n);

// --- random meshes ---------------------------------------------------------------------------
// One random scene and what it must give.
struct RandomCase {
    Scene scene;
    std::string what;
    bool reject = false;          // must throw InputError
    bool nothing = false;         // only zero-area triangles: no pixel may be hit
    bool have_footprint = false;  // compare with `footprint` (screen polygon)
    bool from_trace = false;      // the footprint is these mesh vertices as recorded
    std::vector<std::uint32_t> outline;
    Polygon footprint;
    double per_px = 2e-6;    // tolerance's growth with the coordinates (see tolerance())
    double far = 0.0;        // huge fans: the rim's radius in pixels
    bool straddles = false;  // perspective: vertices on both sides of the near plane
};

using Rng = std::mt19937_64;

void random_look(Rng& g, Scene& s);  // a shading mode, an exponent, maybe transparency and a light
// `kind` 0 ordinary, 1 needles and slivers, 2 huge (1e4, 1e6 or 1e30 px), 3 huge (1e7 to 1e30)
RandomCase random_fan(Rng& g, int kind);
RandomCase random_grid(Rng& g);
RandomCase random_perspective(Rng& g);
RandomCase random_degenerate(Rng& g);   // zero-area triangles only
RandomCase random_invalid(Rng& g);      // must be refused
RandomCase random_case(Rng& g, int i);  // of the kinds above, in the proportions of i % 10
Scene flipped(Scene s);                 // every triangle in the other winding
std::uint64_t seed_of_run();            // SHADELAB_SEED, else 20261216

}  // namespace shadelab::test::conformance
