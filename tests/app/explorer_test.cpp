// The explorer's logic without a window: state → Material → LocalModel → lines (lecture §4.3).
#include <catch2/catch.hpp>

#include <cmath>

#include "shadelab/app/app.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::WithinAbs;

TEST_CASE("The explorer's state maps field by field onto the Material", "[app][explorer]") {
    ExplorerState s;
    s.K_d = {0.8f, 0.4f, 0.2f};
    s.schlick = true;
    s.K_r = 0.04f;
    s.n = 42.0f;
    s.ambient = AmbientMode::Constant;
    s.ambient_constant = 0.07f;
    s.transparent = true;
    s.K_0 = 0.8f;
    s.K_1 = 0.1f;
    s.p = 3.0f;
    const Material m = explorer_material(s);
    CHECK(m.K_d == glm::vec3(0.8f, 0.4f, 0.2f));
    CHECK(m.specular == SpecularModel::Schlick);
    CHECK(m.K_r == glm::vec3(0.04f));
    CHECK(m.n == 42.0f);
    CHECK(m.ambient == AmbientMode::Constant);
    CHECK(m.ambient_constant == glm::vec3(0.07f));
    CHECK(m.transparent);
    CHECK(m.K_0 == 0.8f);
    CHECK(m.K_1 == 0.1f);
    CHECK(m.p == 3.0f);
}

TEST_CASE("The explorer's defaults are the lecture's material", "[app][explorer]") {
    const Material lecture;
    const Material m = explorer_material(ExplorerState{});
    CHECK(m.K_d == lecture.K_d);
    CHECK(m.K_r == lecture.K_r);
    CHECK(m.n == lecture.n);
    CHECK(m.ambient == lecture.ambient);
    CHECK(m.ambient_fraction == lecture.ambient_fraction);
    CHECK(m.transparent == lecture.transparent);
    CHECK(m.K_0 == lecture.K_0);
    CHECK(m.K_1 == lecture.K_1);
}

TEST_CASE("The explorer's model uses its angles and light", "[app][explorer]") {
    ExplorerState s;
    s.theta_deg = 60.0f;
    s.alpha_deg = 60.0f;
    s.n = 2.0f;
    s.L_p = 2.0f;
    const LocalModel m = explorer_model(s);
    // L_d = K_d · L_p · cos θ = 0.8 · 2 · 0.5 = 0.8 (tolerance: float cos 60°)
    CHECK_THAT(m.L_d.x, WithinAbs(0.8, 1e-5));
    // L_r = K_r · L_p · cos² α = 0.5 · 2 · 0.25 = 0.25
    CHECK_THAT(m.L_r.x, WithinAbs(0.25, 1e-5));
    // The panel's lines are formula.h's lines for the same model.
    const auto lines = explorer_lines(s);
    REQUIRE_FALSE(lines.empty());
    CHECK(lines.back().term == FormulaTerm::L);
    CHECK_THAT(lines.back().value, WithinAbs(m.L.x, 0.0));
}

TEST_CASE("The ambient note shows exactly when the fraction rule gives zero ambient",
          "[app][explorer]") {
    ExplorerState s;
    s.theta_deg = 120.0f;  // faces away: L_d = L_r = 0
    CHECK(ambient_note_applies(s, explorer_model(s)));
    s.ambient = AmbientMode::Constant;
    CHECK_FALSE(ambient_note_applies(s, explorer_model(s)));
    s = ExplorerState{};  // lit: θ = 45°
    CHECK_FALSE(ambient_note_applies(s, explorer_model(s)));
}

TEST_CASE("cos^n α is plotted over 0°–90° with the lighting module's specular_power",
          "[app][explorer]") {
    const auto ys = cos_n_curve(10.0f, 91);
    REQUIRE(ys.size() == 91);
    CHECK(ys.front() == 1.0f);                               // cos^10 0° = 1
    CHECK_THAT(ys.back(), WithinAbs(0.0, 1e-6));             // cos 90° ≈ −4e-8 → 0
    CHECK_THAT(ys[60], WithinAbs(std::pow(0.5, 10), 1e-6));  // cos^10 60° = 1/1024
    CHECK(cos_n_curve(0.0f, 5)[2] == 1.0f);                  // n = 0: cos^0 α = 1 for α < 90°
    CHECK(cos_n_curve(10.0f, 1).empty());
}

TEST_CASE("The diagram puts L and R mirrored about N and V at α from R", "[app][explorer]") {
    ExplorerState s;
    s.theta_deg = 30.0f;
    s.alpha_deg = 30.0f;
    const DiagramVectors v = diagram_vectors(s);
    CHECK(v.N == glm::vec2(0.0f, 1.0f));
    CHECK_THAT(v.L.x, WithinAbs(-0.5, 1e-6));  // sin 30° on the left
    CHECK_THAT(v.R.x, WithinAbs(0.5, 1e-6));   // mirrored
    CHECK_THAT(v.V.x, WithinAbs(0.0, 1e-6));   // θ − α = 0: V along N
    CHECK_THAT(v.V.y, WithinAbs(1.0, 1e-6));
}

TEST_CASE("Swatch colours are clamped to [0, 1] only for display", "[app][explorer]") {
    // A light of L_p = 2 head-on (θ = 0°): L_d = K_d · L_p · cos θ = 0.8 · 2 · 1 = 1.6, and
    // with α = 90° (cos^n α = 0) and the tenth of ambient, L = 1.6 + 0 + 0.16 = 1.76 > 1.
    ExplorerState s;
    s.theta_deg = 0.0f;
    s.alpha_deg = 90.0f;
    s.L_p = 2.0f;
    const LocalModel m = explorer_model(s);
    CHECK_THAT(m.L.x, WithinAbs(1.76, 1e-5));  // the model keeps the unclamped value
    // The table shows it and marks the clamp; only the swatch is clamped.
    bool clamped_line = false;
    for (const FormulaLine& l : explorer_lines(s))
        if (l.term == FormulaTerm::L && l.special == FormulaCase::Clamped) clamped_line = true;
    CHECK(clamped_line);
    CHECK(display_colour(m.L) == glm::vec3(1.0f));
    CHECK(display_colour({-0.25f, 0.5f, 3.0f}) == glm::vec3(0.0f, 0.5f, 1.0f));
}

TEST_CASE("Shortcuts switch language, scale the font and quit", "[app][shortcuts]") {
    AppState s;
    REQUIRE(s.view.language == Language::JapaneseEnglish);
    apply_shortcut(s, Shortcut::Language);
    CHECK(s.view.language == Language::Japanese);
    apply_shortcut(s, Shortcut::Language);
    CHECK(s.view.language == Language::English);
    apply_shortcut(s, Shortcut::Language);
    CHECK(s.view.language == Language::JapaneseEnglish);

    apply_shortcut(s, Shortcut::Larger);
    CHECK_THAT(s.view.font_scale, WithinAbs(1.1, 1e-5));
    CHECK(s.fonts_dirty);
    for (int i = 0; i < 50; ++i) apply_shortcut(s, Shortcut::Larger);
    CHECK_THAT(s.view.font_scale, WithinAbs(kMaxFontScale, 1e-5));
    for (int i = 0; i < 50; ++i) apply_shortcut(s, Shortcut::Smaller);
    CHECK_THAT(s.view.font_scale, WithinAbs(kMinFontScale, 1e-5));
    apply_shortcut(s, Shortcut::ResetSize);
    CHECK_THAT(s.view.font_scale, WithinAbs(kDefaultFontScale, 1e-5));

    apply_shortcut(s, Shortcut::Help);
    CHECK(s.view.show_shortcuts);
    apply_shortcut(s, Shortcut::Quit);
    CHECK(s.quit);
}

TEST_CASE("Without a Japanese font the UI falls back to English", "[app][shortcuts]") {
    AppState s;
    s.japanese_font = false;
    CHECK(effective_language(s) == Language::English);
}
