// The local-model explorer (lecture §4.3): its state, and the plain functions that turn the
// state into what the panel shows. Tests call these without a window.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "shadelab/formula.h"
#include "shadelab/lighting.h"

namespace shadelab::app {

// The explorer's inputs. Defaults: the lecture's material (lighting.h) and a light at 30°.
struct ExplorerState {
    float theta_deg = 45.0f;          // θ: N to L, degrees, slider 0–180 (> 90: faces away)
    float alpha_deg = 20.0f;          // α: R to V, degrees, slider 0–180
    float beta_deg = 30.0f;           // β: V to N, degrees, slider 0–90
    float L_p = 1.0f;                 // white light of this intensity in every channel, 0–2
    glm::vec3 K_d{0.8f, 0.8f, 0.8f};  // diffuse coefficient, [0, 1] per channel
    bool schlick = false;             // K_r constant, or Schlick's K_r(θ) with K_r0 = K_r
    float K_r = 0.5f;                 // [0, 1], the same in every channel (a white highlight)
    float n = 10.0f;                  // specular exponent, slider 0–100
    AmbientMode ambient = AmbientMode::Fraction;
    float ambient_fraction = 0.1f;   // the slide's 1/10
    float ambient_constant = 0.05f;  // L_c in every channel
    bool transparent = false;
    float K_0 = 0.9f;                    // K_t at β = 0
    float K_1 = 0.2f;                    // K_t at β = 90°
    float p = 2.0f;                      // transparency strength, 0–10
    glm::vec3 L_b{0.15f, 0.35f, 0.85f};  // the (blue) object behind
};

inline constexpr float kExplorerMaxN = 100.0f;  // the n slider's range: 0–100
inline constexpr float kLectureMaxN = 10.0f;    // the lecture's range 0–10, marked

Material explorer_material(const ExplorerState& s);
LocalModel explorer_model(const ExplorerState& s);  // via local_model_from_angles
std::vector<FormulaLine> explorer_lines(const ExplorerState& s);

// The ambient note of lecture §4.3.3 applies: fraction rule and no direct light in some channel.
bool ambient_note_applies(const ExplorerState& s, const LocalModel& m);

// cos^n α sampled at `samples` evenly spaced α in [0°, 90°] (specular_power from lighting.h).
std::vector<float> cos_n_curve(float n, int samples);

// A colour for the swatch: each channel clamped to [0, 1] (colours are clamped only at output).
glm::vec3 display_colour(glm::vec3 L);

// The vectors of the diagram, in its plane with N up: L at θ on the left, R its mirror image,
// V at α from R towards N. Unit 2D vectors (x right, y up). For θ > 90° L (and R) point
// below the surface: the face is turned away from the light and the diagram says so.
struct DiagramVectors {
    glm::vec2 N, L, R, V;
    bool faces_away = false;  // cos θ < 0 beyond float rounding (θ > 90°): L below the surface
};
DiagramVectors diagram_vectors(const ExplorerState& s);

// The point the cos^n α plot marks: the value the terms table uses (the model's cos^n α,
// 0 where there is no specular at all, e.g. cos θ <= 0), and whether that is the curve's
// value at α (false: the mark sits at 0 below the curve, with the reason).
struct PlotMark {
    float value = 0.0f;
    bool on_curve = true;
    FormulaCase reason = FormulaCase::Normal;  // why not on the curve (NoSpecularBack, InShadow)
};
PlotMark plot_mark(const LocalModel& m);

// Where the results go, from the size of the results area and the font size (pixels), so that
// nothing is cut from 1024 × 768 up to 4K and at font scales 0.6–2.5. Roomy: the terms table
// scrolls in its own area above a row of the three figures. Compact (narrow or short in font
// units: a projector, large text): the results scroll as one page, the terms table at its
// natural height and the figures below it, wrapped onto rows so each keeps a readable size.
struct FigureRect {
    float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;  // relative to the figures' top left corner
};
struct ResultsLayout {
    bool compact = false;
    float figures_h = 0.0f;  // the height of all figures (rows and gaps)
    FigureRect swatch, plot, diagram;
};
inline constexpr float kFigureMinWidth = 10.0f;   // plot and diagram, in font sizes
inline constexpr float kFigureMinHeight = 11.0f;  // in font sizes
ResultsLayout results_layout(float width, float height, float font_px, float swatch_w, float gap);

}  // namespace shadelab::app
