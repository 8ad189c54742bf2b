// The visualizer: one AppState, one free function per panel, and the frame loop (run_app).
// SDL2 + OpenGL 3.3 core + Dear ImGui 1.86. What a panel says comes from plain functions
// (explorer.h, labels.h, formula.h) that tests call without a window.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "shadelab/app/explorer.h"
#include "shadelab/app/labels.h"
#include "shadelab/app/lesson_panel.h"
#include "shadelab/app/player_panel.h"

namespace shadelab::app {

inline constexpr float kDefaultFontScale = 1.0f;
inline constexpr float kMinFontScale = 0.6f;
inline constexpr float kMaxFontScale = 2.5f;
inline constexpr float kFontScaleStep = 0.1f;
inline constexpr float kBaseFontPixels = 22.0f;  // at font scale 1: readable on a projector

// The view: how things are shown, not what.
struct ViewState {
    Language language = Language::JapaneseEnglish;
    float font_scale = kDefaultFontScale;  // kMinFontScale–kMaxFontScale; rebuilds the font atlas
    bool show_shortcuts = false;           // the Help → Keyboard shortcuts window
    bool full_screen = false;              // F11; the frame loop applies it to the window
    // Presentation mode (P, --present): the canvas and the current step's formula, large, in
    // one language, the timeline a thin bar (presentation.cpp).
    bool present = false;
    int scroll_to_figures = 0;  // > 0: scroll a compact page to the figures (for so many frames)
};

enum class Tab { Player, Explorer };

struct AppState {
    ExplorerState explorer;
    PlayerUi player;          // the step-through player (player_panel.h)
    LessonSession lesson;     // the lesson beside the player (lesson_panel.h), when one is open
    Tab tab = Tab::Explorer;  // the tab shown; opening a file shows the player
    ViewState view;
    bool japanese_font = true;  // false: no font with Japanese glyphs was found: English only
    std::string font_message;   // why the fonts are not the preferred ones, else empty
    bool fonts_dirty = false;   // font_scale changed: rebuild the atlas before the next frame
    bool close_popups = false;  // Esc: close the open menu or popup in the next frame
    bool quit = false;
    // Quitting with bookmarks not saved asks once (may_quit); the prompt opens next frame.
    bool quit_asked = false, ask_save_bookmarks = false;
    // What the platform adds to the menu bar after Help (the page's links); empty on the
    // desktop.
    std::function<void(AppState&, Language)> platform_menu;
    // When set (tests), every text the player's and the lesson's windows draw is appended,
    // as ImGui's log writes it: one line per row of widgets, the canvas's labels included.
    std::string* text_log = nullptr;
};
// The text log of one window: started after its Begin, collected before its End.
void start_text_log(const AppState& s);
void collect_text_log(AppState& s);

// The keyboard shortcuts, independent of SDL so tests can press them. Escape is the Esc key
// (press_escape); Quit is the menu's Help → Quit.
// The player's keys act on the player tab only.
enum class Shortcut {
    Language,
    Larger,
    Smaller,
    ResetSize,
    Help,
    FullScreen,
    Escape,
    Quit,
    PlayPause,
    StepForward,
    StepBack,
    CoarserForward,
    CoarserBack,
    First,
    Last,
    NewNumbers,        // the lesson panel's random question, posed again with new numbers
    FirstDifference,   // side by side: both sides to the first difference
    Present,           // presentation mode on / off
    ZoomToStep,        // the canvas frames the current triangle or scanline; again: fit
    PageForward,       // Page Down / Up (a clicker): the next / previous step; with a lesson
    PageBack,          // open and not presenting, the lesson panel's (it reads those keys)
    Bookmark,          // B: bookmark the current step (a popup asks its name)
    NextBookmark,      // ]: the next bookmark's step
    PreviousBookmark,  // [: the previous bookmark's step
    SaveBookmarks,     // Ctrl+S: the bookmarks written beside the opened file
};
struct ShortcutInfo {
    Shortcut shortcut;
    const char* keys;  // "L", "+ / =", ...
    Text description;
};
inline constexpr ShortcutInfo kShortcuts[] = {
    {Shortcut::Language, "L", Text::KeyLanguage},
    {Shortcut::Larger, "+ / =", Text::KeyLarger},
    {Shortcut::Smaller, "\u2212 / -", Text::KeySmaller},
    {Shortcut::ResetSize, "0", Text::KeyReset},
    {Shortcut::Help, "F1", Text::KeyHelp},
    {Shortcut::FullScreen, "F11", Text::KeyFullScreen},
    {Shortcut::FullScreen, "F", Text::KeyFullScreen},
    {Shortcut::Escape, "Esc", Text::KeyEscape},
    {Shortcut::PlayPause, "Space", Text::KeyPlay},
    {Shortcut::StepForward, "\u2192 / \u2190", Text::KeyStep},
    {Shortcut::PageForward, "PgDn / PgUp", Text::KeyPage},
    {Shortcut::CoarserForward, "Shift + \u2192 / \u2190", Text::KeyCoarser},
    {Shortcut::First, "Home / End", Text::KeyHomeEnd},
    {Shortcut::NewNumbers, "N", Text::KeyNewNumbers},
    {Shortcut::FirstDifference, "D", Text::KeyFirstDifference},
    {Shortcut::Present, "P", Text::KeyPresent},
    {Shortcut::ZoomToStep, "Z", Text::KeyZoomStep},
    {Shortcut::Bookmark, "B", Text::KeyBookmark},
    {Shortcut::NextBookmark, "] / [", Text::KeyBookmarkJump},
    {Shortcut::SaveBookmarks, "Ctrl+S", Text::SaveBookmarks},
};
// Escape with `popup_open` telling whether a menu or popup is open (ImGui's popup stack);
// other shortcuts ignore it.
void apply_shortcut(AppState& s, Shortcut k, bool popup_open = false);

// Esc closes what is open, topmost first, and quits only when nothing is: an open menu or
// popup, then the shortcuts window, then presentation mode, then full screen.
enum class EscapeAction { ClosePopup, CloseShortcuts, LeavePresentation, LeaveFullScreen, Quit };
EscapeAction escape_action(const AppState& s, bool popup_open);
EscapeAction press_escape(AppState& s, bool popup_open);  // does it; returns what it did
// With an ImGui context: is a menu or popup open (the popup stack is not empty)?
bool any_popup_open();
// Call right after ImGui::NewFrame(): carries out what the keys asked between frames (Esc:
// close the open menus and popups, and nothing else).
void apply_frame_requests(AppState& s);
void set_font_scale(AppState& s, float scale);   // clamps, marks the fonts dirty on change
Language effective_language(const AppState& s);  // English when no Japanese font was found

// --- Panels: free functions over AppState, called in order by the frame function --------
void draw_main_menu(AppState& s);  // app_menus.cpp
void draw_local_model_explorer(AppState& s);
void draw_shortcuts_window(AppState& s);  // app_menus.cpp
void draw_player(AppState& s);            // player_window.cpp
// One frame's panels in order, between ImGui::NewFrame and ImGui::Render (app_menus.cpp):
// the requests of the keys, the menu, the player or the explorer, the lesson beside the
// player, the shortcuts. run_app's window draws it, and the tests' headless frames.
// `before_window`, when given, is called before each of them (the page's text dump starts
// ImGui's log there: each window's end stops it).
void draw_frame(AppState& s, void (*before_window)() = nullptr);
// Opens a scene or trace in the player and shows its tab; a bad file leaves the player as it
// was, with the message in the window (and on stderr). Returns whether it opened.
bool open_in_player(AppState& s, const std::string& file);
// Opens what File → Open or a drop names: `typed` resolved as the command line resolves its
// inputs (formats::resolve_input_path: "lessons/…" from any working directory), a lesson
// file as a lesson (its panel beside the player), else a scene or trace (closing the lesson
// open, if any). A failure is as for open_in_player. Returns whether it opened.
bool open_path(AppState& s, const std::string& typed);
// Whether `file` starts as a lesson file does ({ … "shadelab_lesson" … }).
bool is_lesson_file(const std::filesystem::path& file);
// Opens two traces (or scenes) side by side: `reference` in the player and `student` beside
// it, stepping together (side_by_side.h). A file that does not open, or two of different
// sizes: the message in the window (and on stderr), and what did open is shown alone.
// Labels, when given, name the sides instead of the files' paths; `role` says whether the
// right is graded against the left (an exercise) or the two are compared (PairRole). Returns
// whether both opened as a pair.
bool open_side_by_side(AppState& s, const std::string& reference, const std::string& student,
                       const std::string& reference_label = "",
                       const std::string& student_label = "", PairRole role = PairRole::Compared);
// --- Bookmarks (bookmark_panel.cpp; the file and the list are bookmarks.h's) ---------------
// To the next (dir > 0) or previous bookmark of the current step; none: stays.
void jump_to_bookmark(PlayerUi& ui, int dir);
// Writes the bookmarks beside the opened file; a failure goes to the window's message.
bool save_bookmarks(PlayerUi& ui);
// Before the opened file is replaced (another file, a lesson, two side by side): bookmarks
// not saved are saved, so that none is lost unasked (a failure: the window's message).
void keep_bookmarks(PlayerUi& ui);
// The bookmarks kept for `opened` (just opened in ui's player); a bad file: none, and why in
// the window's message.
void open_bookmarks_of(PlayerUi& ui, const std::filesystem::path& opened);
// Call when s.quit is set: false (and quit cleared) the first time bookmarks are not saved,
// after opening the prompt that asks whether to save them; else true.
bool may_quit(AppState& s);
// Play: advances by speed × dt steps of the chosen grain.
void advance_player(AppState& s, double dt_seconds);

// --- Running the window -------------------------------------------------------------------
struct RunOptions {
    std::string screenshot;  // non-empty: render `frames` frames, save this PNG, exit
    int frames = 3;          // frames rendered before the screenshot (>= 1)
    Language language = Language::JapaneseEnglish;
    int width = 1600;
    int height = 1000;
    float font_scale = kDefaultFontScale;  // kMinFontScale–kMaxFontScale
    float theta_deg = -1.0f;               // >= 0: the explorer's θ at start (else its default)
    bool scroll_to_figures = false;        // start with a compact page scrolled to its figures
    // The player: a scene or trace to open (the player tab is then shown), and where to start.
    std::string open;
    std::string lesson;  // a lesson file: the lesson panel beside the player (lesson_panel.h)
    // Driving the lesson (lesson.step > 0): to that step, an attempt, an answer checked; then
    // the screenshot. The progress file is then neither read nor written.
    LessonDrive lesson_drive;
    // Side by side: `open` is the reference and `compare` the trace beside it (a student's);
    // the labels name them in the window; `message` is shown in the player (and printed), e.g.
    // why the student's side could not be made.
    std::string compare, open_label, compare_label, message;
    bool graded = false;  // side by side: an exercise (graded words and tint), else compared
    bool first_difference = false;  // side by side: start at the first difference
    bool present = false;           // start in presentation mode (ViewState::present)
    std::string seek;               // a step number, or a step name: "pixel 20,14", "scanline 14",
                                    // "triangle 3", "vertex 2" (of object 0, or "... of object N")
    std::optional<Grain> grain;     // the stepping grain
    std::optional<glm::ivec2> inspect;      // the inspector shows this pixel
    std::optional<PlayerView> view;         // the side view
    std::optional<ShadingMode> shading;     // re-trace in this mode
    int image_width = 0, image_height = 0;  // > 0: re-trace at this size
    bool play = false;                      // start playing
    float zoom = 0.0f;                      // canvas pixels per image pixel (0: fit)
    // Measurements: render so many frames scrubbing the whole trace, print the frame times
    // (median, 99th percentile), the time of a parameter change to its redrawn frame, the
    // resident memory; then exit.
    int bench_frames = 0;
};
enum class RunStatus { Ok, NoDisplay, Failed };
struct RunResult {
    RunStatus status = RunStatus::Ok;
    std::string detail;                   // what failed (SDL's message, a file name)
    std::string option = "--screenshot";  // Failed: the option it is about
};
// Throws InputError, before any window, for a lesson that cannot be driven as asked (a bad
// lesson file, a step out of range, an answer that is not one: lesson_panel.h check_drive).
RunResult run_app(const RunOptions& options);

}  // namespace shadelab::app
