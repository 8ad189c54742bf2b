// The back-facing case in the explorer's figures: the diagram puts L below the surface and
// says so; the cos^n α plot marks the value the terms table uses.
#include <catch2/catch.hpp>

#include "shadelab/app/app.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::WithinAbs;

TEST_CASE("For θ > 90° the diagram draws L below the surface, marked as facing away",
          "[app][diagram]") {
    ExplorerState s;
    s.theta_deg = 120.0f;
    const DiagramVectors v = diagram_vectors(s);
    CHECK(v.faces_away);
    CHECK_THAT(v.L.y, WithinAbs(-0.5, 1e-6));  // cos 120° below the surface
    CHECK(v.L.x < 0.0f);                       // still on the light's side
    CHECK_THAT(v.R.y, WithinAbs(-0.5, 1e-6));  // the mirror image, below too
    s.theta_deg = 90.0f;                       // grazing: cos θ ≈ −4e-8 is not "away"
    CHECK_FALSE(diagram_vectors(s).faces_away);
    s.theta_deg = 45.0f;
    CHECK_FALSE(diagram_vectors(s).faces_away);
}

TEST_CASE("The plot marks the table's cos^n α: 0 with no specular, the curve's value else",
          "[app][diagram]") {
    ExplorerState s;  // θ = 45°, α = 20°, n = 10
    PlotMark m = plot_mark(explorer_model(s));
    CHECK(m.on_curve);
    CHECK_THAT(m.value, WithinAbs(0.537, 5e-4));  // cos^10 20° = 0.5386…
    CHECK_THAT(m.value, WithinAbs(cos_n_curve(10.0f, 91)[20], 1e-5));

    s.theta_deg = 120.0f;  // faces away: the table says cos^n α = 0.000
    m = plot_mark(explorer_model(s));
    CHECK_FALSE(m.on_curve);
    CHECK(m.value == 0.0f);
    CHECK(m.reason == FormulaCase::NoSpecularBack);
    // ...and it is the value of the table's cos^n α line.
    for (const FormulaLine& l : explorer_lines(s))
        if (l.term == FormulaTerm::CosNAlpha) CHECK(l.value == m.value);
}

TEST_CASE("At θ = 90° the terms table says grazing, not faces away", "[app][diagram]") {
    ExplorerState s;
    s.theta_deg = 90.0f;
    bool grazing = false;
    for (const FormulaLine& l : explorer_lines(s)) {
        if (l.term == FormulaTerm::CosTheta) {
            CHECK(l.special == FormulaCase::Grazing);
            CHECK(l.note == "grazing: cos \u03b8 = 0");
            CHECK(l.note_ja == "\u304b\u3059\u3081\u308b\u5149: cos \u03b8 = 0");
            grazing = true;
        }
        CHECK(l.special != FormulaCase::FacesAway);
    }
    CHECK(grazing);
}
