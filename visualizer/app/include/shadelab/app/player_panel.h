// The player's window state and the plain functions behind its panels: the formula panel's
// lines, the algorithm panel's pseudocode and highlighted line, the inspector's text
// (player_panel.cpp). Tests call these without a window; the player_*.cpp files beside it
// draw them with Dear ImGui (the comparison's renders and row profiles are the course
// module's, step_view.h), the window in player_window.cpp. Textures go through PlayerUi's
// Gpu (gpu.h), so the panels also run in tests, in ImGui's frames without a window.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadelab/app/bookmarks.h"
#include "shadelab/app/explorer.h"
#include "shadelab/app/gpu.h"
#include "shadelab/app/labels.h"
#include "shadelab/app/player.h"
#include "shadelab/app/side_by_side.h"
#include "shadelab/course/concealment.h"

namespace shadelab::app {

enum class PlayerView { Inspector, Parameters, Normals, Lighting, Compare };
// "inspector", "parameters", "normals", "lighting", "compare" (the --view names); none else.
std::optional<PlayerView> parse_player_view(std::string_view name);

// Flat, Gouraud and Phong of the same scene, drawn once when asked (no trace).
struct Comparison {
    std::uint64_t generation = ~0ull;  // the player's generation it was made for
    std::array<Image, 3> images;       // flat, Gouraud, Phong
    std::array<RenderStats, 3> stats;
    std::array<TextureId, 3> textures{};
};

// One canvas's texture: the image composed for display (written pixels, those to come
// dimmed, differing pixels tinted), uploaded again only where rows changed.
struct CanvasCache {
    TextureId texture = 0;
    int texture_w = 0, texture_h = 0;
    std::uint64_t shown_k = ~0ull, shown_generation = ~0ull;
    int marked = -1;  // the tint the texture was made with (-1: none yet)
    std::vector<std::uint8_t> display;
};

struct PlayerUi {
    std::shared_ptr<Player> player = std::make_shared<Player>();
    Gpu* gpu = &null_gpu();  // where the textures go: the window's OpenGL, or a test's
    bool playing = false;
    float speed = 30.0f;  // steps of the grain per second
    double carry = 0.0;   // fractional steps owed by play
    Grain grain = Grain::Scanline;
    PlayerView view = PlayerView::Inspector;
    bool view_requested = false;  // select `view`'s tab in the next frame
    // The canvas: zoom in screen pixels per image pixel (0: fit the panel), pan in image
    // pixels (the image point at the panel's centre).
    float zoom = 0.0f;
    float pan_x = -1.0f, pan_y = -1.0f;  // < 0: the image's centre
    int inspect_x = -1, inspect_y = -1;  // the inspected pixel, or -1
    // Z: frame the current triangle (or scanline) in the next frame; again: fit.
    bool zoom_to_step_requested = false, zoomed_to_step = false;
    bool pointer_moved = false;  // the canvas's coordinate tooltip waits for the pointer to move
    float timeline_h = 0.0f;     // the timeline's height as last laid out (it wraps when narrow)
    // Its height with every control on its rows, at the width and text size measured: when
    // that takes too much of the column, the timeline is compact (player_window.cpp).
    float timeline_full_h = 0.0f, timeline_full_w = 0.0f, timeline_full_fs = 0.0f;
    float views_bar_h = 0.0f;     // the side views' tabs (or buttons) as last laid out
    bool formula_scroll = false;  // scroll the formula panel to the step's own line
    std::string message;          // the last error, shown until dismissed
    bool retrace_requested = false;
    int profile_row = -1;  // the comparison's row (-1: the current scanline's, or the middle)
    float orbit_yaw = 0.6f, orbit_pitch = 0.7f;  // the normal view: about N_v, elevation
    int jump_triangle = 0, jump_y = 0, jump_x = 0, jump_py = 0;
    bool open_dialog = false;
    std::string dialog_dir;  // the folder listed (empty: the project's lessons/scenes)
    std::vector<std::pair<std::string, std::string>> dialog_lessons;  // (file, title)
    std::string dialog_message;  // why the last path typed or chosen did not open
    std::array<char, 1024> path_field{};
    std::array<int, 2> size_field{};  // the image-size field, set from the trace when it changes
    std::uint64_t size_generation = ~0ull;
    std::shared_ptr<Comparison> comparison;
    // The lecture's bookmarks of the file open (bookmarks.h); B asks a name in a popup.
    BookmarkList bookmarks;
    bool bookmark_popup = false;  // open the naming popup in the next frame
    // False in the browser, whose files are in memory: bookmarks last until the page reloads,
    // and Save says so instead of writing a file that would vanish.
    bool bookmarks_persist = true;
    std::array<char, 256> bookmark_name{};
    // Caches: the canvas texture and the formula text, remade when the step changes.
    CanvasCache canvas;
    std::uint64_t formula_k = ~0ull, formula_generation = ~0ull;
    Language formula_lang = Language::English;
    std::vector<std::pair<bool, std::string>> formula_text;  // (is a formula, the line)
    std::size_t formula_focus = 1;                           // formula_focus_line's
    int algorithm_grain = -1;  // the grain the algorithm panel last scrolled to
    // Side by side (side_by_side.h): `player` is the reference, `pair` holds the student's
    // player beside it; both canvases step together. Closed by opening another file.
    std::shared_ptr<SideBySide> pair;
    CanvasCache student_canvas;
    bool mark_differences = true;  // tint the pixels whose colours differ
    std::uint64_t compared_k = ~0ull, compared_student_k = ~0ull;
    Language compared_lang = Language::English;
    ComparedFormulas compared;  // the pair's formula panel, remade when a step changes
    bool compared_scroll = false;
    // While a lesson's question is open: what it hides (concealment.h), in every panel.
    // Set and cleared through set_concealment, which also remakes the cached texts.
    std::optional<course::Concealment> conceal;
};
// Hides what an open question asks in every panel (none: shows everything again).
void set_concealment(PlayerUi& ui, std::optional<course::Concealment> c);

// --- the panels' texts --------------------------------------------------------------------
// The formula panel: the current step named ("scanline y = 14 of triangle 0 of object 0"),
// then the derivation lines as `shadelab trace show` prints them (to_text), each with
// whether it carries a formula. Japanese lines in Japanese (with English after them in ja+en).
// While `hide` is given, what it hides reads "?" (concealment.h).
std::vector<std::pair<bool, std::string>> formula_panel_text(
    const Player& p, Language lang, const course::Concealment* hide = nullptr);
// The line of formula_panel_text the step is about, where the panel opens (the lines before
// it folded): I_p (or N_p, L_t) at a pixel, x_a at a scanline, N_v at a normal averaging; 1
// (the first after the heading) at the other steps. `hide` as for formula_panel_text.
std::size_t formula_focus_line(const Player& p, Language lang,
                               const course::Concealment* hide = nullptr);

// The algorithm panel: the procedure of one shading mode in the lecture's terms, one line per
// statement, each tagged with the grain of the step that runs it.
struct AlgorithmLine {
    int indent = 0;
    Grain grain = Grain::Object;
    bool runs_step = false;  // this line is where a step of `grain` happens
    const char* ja = "";
    const char* en = "";
    std::optional<Formula> formula;  // shown after the words: formula_text (formula.h)
};
const std::vector<AlgorithmLine>& algorithm_lines(ShadingMode mode);
// The line of the current step (the first line running that grain), or -1.
int algorithm_current_line(ShadingMode mode, Grain g);
ShadingMode current_mode(const Player& p);  // of the current step's object

// The inspector at pixel (x, y): its decided derivation (trace show --pixel), then one line
// per record at the pixel in drawing order.
std::vector<std::string> inspector_text(const Player& p, int x, int y, Language lang,
                                        const course::Concealment* hide = nullptr);

// --- the keys and seeking (player_seek.cpp) -----------------------------------------------
// The player's shortcuts (Space, arrows, Home/End) acting on the player's state.
void player_shortcut(PlayerUi& ui, int key);  // key: a Shortcut's value (app.h)

// Parses a --seek value ("1234", "pixel 20,14", "scanline 14 of triangle 0", "triangle 3",
// "vertex 2", optionally "... of object N") and seeks; throws InputError(BadArgument) naming it.
void seek_by_text(Player& p, const std::string& text);

// The explorer's N, L, R, V diagram (explorer_panel.cpp), for the player's lighting view.
void draw_lighting_diagram(const ExplorerState& e, Language lang, float width, float height);

}  // namespace shadelab::app
