// What the player's panel files share, private to the app: the colours, the small drawing
// helpers, and one function per panel that draw_player (player_window.cpp) calls in order.
// Each panel draws PlayerUi (player_panel.h) with Dear ImGui; none owns data.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <imgui.h>

#include "shadelab/app/app.h"

namespace shadelab::app::player_ui {

// --- colours ---------------------------------------------------------------------------------
inline const ImVec4 kHeading{0.55f, 0.80f, 1.00f, 1.0f};
inline const ImVec4 kDimText{0.62f, 0.62f, 0.66f, 1.0f};
inline const ImVec4 kError{1.00f, 0.45f, 0.40f, 1.0f};
inline const ImVec4 kHighlight{1.00f, 0.85f, 0.30f, 1.0f};

// --- texts (player_panel.cpp) ----------------------------------------------------------------
Text grain_text(Grain g);
// "step 12 / 99 · scanline: scanline y = 14 of triangle 0 of object 0"
std::string step_heading(const Player& p, Language lang);

// "» NAME" when the current step is bookmarked, else "" (bookmark_panel.cpp).
std::string bookmark_heading(const PlayerUi& ui);

// --- drawing helpers (player_widgets.cpp) ----------------------------------------------------
// Text with a dark backing, so that it reads over any image; kept inside the clip rectangle.
void tag(ImDrawList* dl, ImVec2 at, ImU32 colour, const std::string& text);
// One line of text wrapped to the panel (text_wrap.h: never inside a number), its
// continuation lines indented under its first.
void wrapped_line(const std::string& text, const ImVec4& colour);
void heading(const std::string& text);  // a panel's title, in kHeading, over a separator
// Between two items of a row that may wrap: the next item (`next_w` wide) goes on the same
// line when it fits in the panel, else on the next.
void flow(float next_w);
float row_width();  // the current window's full content width
// A button's caption broken onto lines (text_wrap.h) so that the button is at most `max_w`
// wide, when it is not already.
std::string fit_caption(const std::string& text, float max_w);
// Uploads a w × h RGB8 image to `texture` through `gpu` (made on first use, nearest
// filtering); tw, th: the texture's size, reallocated when it changes.
void upload(Gpu& gpu, TextureId& texture, int& tw, int& th, int w, int h, const std::uint8_t* rgb);
ImTextureID texture_id(TextureId t);

// --- the panels ------------------------------------------------------------------------------
// player_canvas.cpp: one canvas, `p`'s image and its step's overlays (`mask`: the pixels to
// tint, side by side, or null); draw_canvas is the player's own.
void draw_canvas_of(PlayerUi& ui, Player& p, CanvasCache& cache,
                    const std::vector<std::uint8_t>* mask, const char* id, Language lang,
                    ImVec2 size);
void draw_canvas(PlayerUi& ui, Language lang, ImVec2 size);
// player_timeline.cpp; `compact`: the grain, speed and jumps in the popup of a "…" button.
void draw_timeline(PlayerUi& ui, Language lang, bool compact);
void draw_timeline_bar(PlayerUi& ui, Language lang);  // presentation mode's thin bar
// player_formula_panel.cpp
// The formula panel opens at the step's own line (formula_focus_line), the lines before it
// folded; `focus_only` (presentation mode): the heading and the step's own lines alone.
void draw_formula(PlayerUi& ui, Language lang, ImVec2 size, bool focus_only = false);
void draw_algorithm(PlayerUi& ui, Language lang, ImVec2 size);
// player_window.cpp: the side view `v` (under its tab).
void draw_side_view(PlayerUi& ui, Language lang, PlayerView v);
// open_dialog.cpp: File → Open's dialog (opened by PlayerUi::open_dialog).
void draw_open_dialog(AppState& s, Language lang);
// bookmark_panel.cpp: File's bookmark items (mark, next, previous, save, the list), and the
// popups (a bookmark's name; save before quitting?), drawn over the player.
void bookmark_menu_items(AppState& s, Language lang);
void draw_bookmark_popups(AppState& s, Language lang);
// presentation.cpp: the canvas and the current step's formula, large, over a thin timeline.
void draw_presentation(AppState& s, Language lang);
// player_side_views.cpp: the tabs beside the canvas, and the comparison in its place.
void draw_inspector(PlayerUi& ui, Language lang);
void draw_parameters(PlayerUi& ui, Language lang);
void draw_normals(PlayerUi& ui, Language lang, ImVec2 size);
void draw_lighting(const PlayerUi& ui, Language lang, ImVec2 size);
void draw_compare(PlayerUi& ui, Language lang, ImVec2 size);
// player_pair_view.cpp: side by side, the two canvases and the two derivations.
void draw_pair(PlayerUi& ui, Language lang, ImVec2 size);
void draw_pair_formula(PlayerUi& ui, Language lang, ImVec2 size);

}  // namespace shadelab::app::player_ui
