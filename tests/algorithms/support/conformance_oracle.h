// The conformance cases' oracle: the coverage a footprint must have, computed apart from the
// rasterizer in double precision (edge functions with the top-left tie rule), and a render's
// hits per pixel, counted from its full trace, to compare with it. conformance_test.cpp
// explains the tolerance at the footprint's outline.
#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "shadelab/raster.h"
#include "shadelab/trace.h"

namespace shadelab::test::conformance {

inline constexpr double kPi = std::numbers::pi;

// --- counting --------------------------------------------------------------------------------
// One render with a full trace: the hits per pixel (row-major), one per pixel record.
struct Run {
    Trace trace;
    Image image;
    RenderStats stats;
    std::vector<int> hits;
};
void count_hits(Run& r);
Run run(const Scene& s, const RenderOptions& o = {});
std::vector<int> hits_of_triangle(const Run& r, std::uint32_t t);  // of mesh triangle t only

// --- the oracle ------------------------------------------------------------------------------
using P2 = glm::dvec2;
using Polygon = std::vector<P2>;  // a convex polygon (either orientation) in screen pixels, y down

double signed_area2(const Polygon& p);
enum class Side { Out, In, Near };
// Where the centre q lies against the convex polygon (area2: its signed_area2); tol > 0:
// within tol of an edge is Near; tol == 0: exact, ties by the top-left rule.
Side classify(const Polygon& poly, double area2, P2 q, double tol);
struct Tally {
    long checked = 0;    // pixels compared with the oracle (inside or outside)
    long ambiguous = 0;  // centres within tol of the outline: excluded
};
// The hits against the footprint: 1 inside, 0 outside, at most 1 where ambiguous. "" or the
// first mismatch.
std::string compare(const std::vector<int>& hits, int W, int H, const Polygon& footprint,
                    double tol, Tally& tally);
// The screen positions of mesh vertices as the trace records them.
Polygon screen_of(const Run& r, const std::vector<std::uint32_t>& mesh_vertices);
// The tolerance for centres near the outline, growing with the coordinates by per_px.
double tolerance(const Polygon& p, double per_px);
Polygon convex_hull(Polygon pts);  // counter-clockwise in (x, y), collinear points dropped
// The 3D polygon's part in front of the near plane, as a perspective view maps it (double).
Polygon perspective_footprint(const std::vector<glm::dvec3>& poly, double near, double fov, int W);

}  // namespace shadelab::test::conformance
