// The visualizer's frame loop (SDL2 + OpenGL 3.3 core + Dear ImGui 1.86), its menu, the
// keyboard shortcuts and the font atlas. Panels live in their own files.
// Index: [SECTION] shortcuts · [SECTION] menu and help · [SECTION] fonts · [SECTION] run_app
#include "shadelab/app/app.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include <SDL.h>
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>
#include <imgui_internal.h>  // the popup stack: which menus are open, closing them on Esc

#include "shadelab/app/fonts.h"
#include "shadelab/app/screenshot.h"

namespace shadelab::app {

// --- [SECTION] shortcuts -------------------------------------------------------------------
void set_font_scale(AppState& s, float scale) {
    // Round to the step, so that + and − return to the same sizes.
    scale = std::round(std::clamp(scale, kMinFontScale, kMaxFontScale) / kFontScaleStep) *
            kFontScaleStep;
    if (std::abs(scale - s.view.font_scale) < 1e-4f) return;
    s.view.font_scale = scale;
    s.fonts_dirty = true;
}

EscapeAction escape_action(const AppState& s, bool popup_open) {
    if (popup_open) return EscapeAction::ClosePopup;
    if (s.view.show_shortcuts) return EscapeAction::CloseShortcuts;
    if (s.view.full_screen) return EscapeAction::LeaveFullScreen;
    return EscapeAction::Quit;
}

EscapeAction press_escape(AppState& s, bool popup_open) {
    const EscapeAction a = escape_action(s, popup_open);
    switch (a) {
        case EscapeAction::ClosePopup:
            s.close_popups = true;
            break;
        case EscapeAction::CloseShortcuts:
            s.view.show_shortcuts = false;
            break;
        case EscapeAction::LeaveFullScreen:
            s.view.full_screen = false;
            break;
        case EscapeAction::Quit:
            s.quit = true;
            break;
    }
    return a;
}

bool any_popup_open() {
    return ImGui::GetCurrentContext() && ImGui::GetCurrentContext()->OpenPopupStack.Size > 0;
}

void apply_frame_requests(AppState& s) {
    if (s.close_popups) {  // Esc with a menu or popup open: close it, and only it
        ImGui::ClosePopupToLevel(0, true);
        s.close_popups = false;
    }
}

void apply_shortcut(AppState& s, Shortcut k, bool popup_open) {
    switch (k) {
        case Shortcut::Language:
            s.view.language = next_language(s.view.language);
            break;
        case Shortcut::Larger:
            set_font_scale(s, s.view.font_scale + kFontScaleStep);
            break;
        case Shortcut::Smaller:
            set_font_scale(s, s.view.font_scale - kFontScaleStep);
            break;
        case Shortcut::ResetSize:
            set_font_scale(s, kDefaultFontScale);
            break;
        case Shortcut::Help:
            s.view.show_shortcuts = !s.view.show_shortcuts;
            break;
        case Shortcut::FullScreen:
            s.view.full_screen = !s.view.full_screen;
            break;
        case Shortcut::Escape:
            press_escape(s, popup_open);
            break;
        case Shortcut::Quit:
            s.quit = true;
            break;
        case Shortcut::PlayPause:
        case Shortcut::StepForward:
        case Shortcut::StepBack:
        case Shortcut::CoarserForward:
        case Shortcut::CoarserBack:
        case Shortcut::First:
        case Shortcut::Last:
        case Shortcut::FirstDifference:
            if (s.tab == Tab::Player) player_shortcut(s.player, int(k));
            break;
        case Shortcut::NewNumbers:
            if (s.tab != Tab::Player || !can_draw_new_numbers(s.lesson)) break;
            try {
                new_numbers(s.lesson, s.player);
            } catch (const std::exception& e) {  // the draw failed: the question stays
                s.lesson.message = e.what();
                std::fprintf(stderr, "shadelab app: %s\n", e.what());
            }
            break;
    }
}

Language effective_language(const AppState& s) {
    return s.japanese_font ? s.view.language : Language::English;
}

// --- [SECTION] menu and help ---------------------------------------------------------------
void draw_main_menu(AppState& s) {
    // The menu bar cannot wrap: in a narrow window (large text) its labels are Japanese alone.
    Language lang = effective_language(s);
    if (lang == Language::JapaneseEnglish &&
        ImGui::GetMainViewport()->WorkSize.x < 48.0f * ImGui::GetFontSize())
        lang = Language::Japanese;
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu(widget_label(Text::MenuFile, lang).c_str())) {
        if (ImGui::MenuItem(label(Text::MenuOpen, lang).c_str())) {
            s.player.open_dialog = true;
            s.tab = Tab::Player;  // the dialog is the player's: on the explorer it would not show
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu(widget_label(Text::MenuView, lang).c_str())) {
        if (ImGui::BeginMenu(widget_label(Text::MenuLanguage, lang).c_str(), s.japanese_font)) {
            const struct {
                Language l;
                const char* name;
            } choices[] = {{Language::JapaneseEnglish, "日本語 + English"},
                           {Language::Japanese, "日本語"},
                           {Language::English, "English"}};
            for (const auto& c : choices)
                if (ImGui::MenuItem(c.name, "L", s.view.language == c.l)) s.view.language = c.l;
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem(label(Text::KeyLarger, lang).c_str(), "+"))
            apply_shortcut(s, Shortcut::Larger);
        if (ImGui::MenuItem(label(Text::KeySmaller, lang).c_str(), "-"))
            apply_shortcut(s, Shortcut::Smaller);
        if (ImGui::MenuItem(label(Text::KeyReset, lang).c_str(), "0"))
            apply_shortcut(s, Shortcut::ResetSize);
        if (ImGui::MenuItem(label(Text::KeyFullScreen, lang).c_str(), "F11", s.view.full_screen))
            apply_shortcut(s, Shortcut::FullScreen);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu(widget_label(Text::MenuHelp, lang).c_str())) {
        if (ImGui::MenuItem(label(Text::MenuShortcuts, lang).c_str(), "F1", s.view.show_shortcuts))
            apply_shortcut(s, Shortcut::Help);
        if (ImGui::MenuItem(label(Text::MenuQuit, lang).c_str())) apply_shortcut(s, Shortcut::Quit);
        ImGui::EndMenu();
    }
    // The two tabs: the player and the local-model explorer.
    ImGui::Separator();
    if (ImGui::MenuItem(widget_label(Text::TabPlayer, lang).c_str(), nullptr, s.tab == Tab::Player))
        s.tab = Tab::Player;
    if (ImGui::MenuItem(widget_label(Text::TabExplorer, lang).c_str(), nullptr,
                        s.tab == Tab::Explorer))
        s.tab = Tab::Explorer;
    // Font size and language at a click, for a lecturer at the projector.
    ImGui::Separator();
    // The buttons stay; their caption goes when the bar is short of room.
    if (ImGui::GetMainViewport()->WorkSize.x >= 30.0f * ImGui::GetFontSize())
        ImGui::TextUnformatted(label(Text::MenuFontScale, lang).c_str());
    if (ImGui::SmallButton(" \u2212 ")) apply_shortcut(s, Shortcut::Smaller);
    ImGui::Text("%.1f\u00d7", s.view.font_scale);
    if (ImGui::SmallButton(" + ")) apply_shortcut(s, Shortcut::Larger);
    ImGui::Separator();
    if (s.japanese_font) {
        const std::string lang_button = std::string(to_string(s.view.language)) + " (L)";
        if (ImGui::SmallButton(lang_button.c_str())) apply_shortcut(s, Shortcut::Language);
    }
    ImGui::EndMainMenuBar();
}

void draw_shortcuts_window(AppState& s) {
    if (!s.view.show_shortcuts) return;
    const Language lang = effective_language(s);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    const std::string title = label(Text::MenuShortcuts, lang) + "###shortcuts";
    if (ImGui::Begin(title.c_str(), &s.view.show_shortcuts,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const ShortcutInfo& k : kShortcuts) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextUnformatted(k.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(label(k.description, lang).c_str());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

// --- [SECTION] fonts -----------------------------------------------------------------------
namespace {

// Greek, punctuation (– “ ”), super/subscripts, arrows and math operators (− ≤ Σ):
// not in ImGui's Japanese range (without them θ comes out as "?").
const ImWchar kSymbolRanges[] = {
    0x0020, 0x00FF,  // Basic Latin + Latin-1 (· ° ×)
    0x0370, 0x03FF,  // Greek
    0x2000, 0x206F,  // General punctuation
    0x2070, 0x209F,  // Superscripts and subscripts
    0x2190, 0x22FF,  // Arrows, mathematical operators
    0,
};

struct Fonts {
    FontFace japanese;
    FontFace symbols;
};

// Rebuilds the atlas at the current font scale. Call between frames.
void build_fonts(AppState& s, const Fonts& f, const ImGuiStyle& base_style) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float px = std::round(kBaseFontPixels * s.view.font_scale);
    ImFontConfig cfg;
    cfg.OversampleH = 1;  // the Japanese range is large; the size is big enough without
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    bool have_base = false;
    if (!f.japanese.path.empty()) {
        cfg.FontNo = f.japanese.index;
        have_base = io.Fonts->AddFontFromFileTTF(f.japanese.path.c_str(), px, &cfg,
                                                 io.Fonts->GetGlyphRangesJapanese()) != nullptr;
        if (have_base) {
            cfg.MergeMode = true;  // the same face again, for its Greek and math glyphs
            io.Fonts->AddFontFromFileTTF(f.japanese.path.c_str(), px, &cfg, kSymbolRanges);
        }
    }
    s.japanese_font = have_base;
    if (!f.symbols.path.empty()) {
        // Fills what the first face lacks (the first face that has a glyph wins).
        cfg.FontNo = f.symbols.index;
        cfg.MergeMode = have_base;
        if (io.Fonts->AddFontFromFileTTF(f.symbols.path.c_str(), px, &cfg, kSymbolRanges))
            have_base = true;
    }
    if (!have_base) {
        ImFontConfig def;
        def.SizePixels = px;
        io.Fonts->AddFontDefault(&def);
    }
    io.Fonts->Build();
    s.font_message = s.japanese_font ? "" : label(Text::FontMissing, Language::English);
    // Scale paddings and spacings with the text.
    ImGuiStyle& style = ImGui::GetStyle();
    style = base_style;
    style.ScaleAllSizes(s.view.font_scale);
    s.fonts_dirty = false;
}

std::optional<Shortcut> shortcut_for(const SDL_Keysym& k) {
    if (k.mod & (KMOD_CTRL | KMOD_ALT | KMOD_GUI)) return std::nullopt;
    switch (k.sym) {
        case SDLK_l:
            return Shortcut::Language;
        case SDLK_PLUS:
        case SDLK_EQUALS:
        case SDLK_KP_PLUS:
            return Shortcut::Larger;
        case SDLK_MINUS:
        case SDLK_KP_MINUS:
            return Shortcut::Smaller;
        case SDLK_0:
        case SDLK_KP_0:
            return Shortcut::ResetSize;
        case SDLK_F1:
            return Shortcut::Help;
        case SDLK_F11:
        case SDLK_f:
            return Shortcut::FullScreen;
        case SDLK_SPACE:
            return Shortcut::PlayPause;
        case SDLK_RIGHT:
            return (k.mod & KMOD_SHIFT) ? Shortcut::CoarserForward : Shortcut::StepForward;
        case SDLK_LEFT:
            return (k.mod & KMOD_SHIFT) ? Shortcut::CoarserBack : Shortcut::StepBack;
        case SDLK_HOME:
            return Shortcut::First;
        case SDLK_END:
            return Shortcut::Last;
        case SDLK_d:
            return Shortcut::FirstDifference;
        case SDLK_ESCAPE:
            return Shortcut::Escape;
        case SDLK_n:
            return Shortcut::NewNumbers;
        default:
            return std::nullopt;
    }
}

// Arrow keys step again while held; the other shortcuts act once per press.
bool repeats(Shortcut k) {
    return k == Shortcut::StepForward || k == Shortcut::StepBack || k == Shortcut::CoarserForward ||
           k == Shortcut::CoarserBack;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// VmRSS of this process, in bytes (0 when /proc is not there).
std::uint64_t resident_bytes() {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0;
    char line[256];
    std::uint64_t kb = 0;
    while (std::fgets(line, sizeof line, f))
        if (std::sscanf(line, "VmRSS: %" SCNu64 " kB", &kb) == 1) break;
    std::fclose(f);
    return kb * 1024;
}

// The render the command line asks for (a mode, an image size), set before opening.
void set_render_options(Player& p, const RunOptions& o) {
    if (!o.shading.empty())
        p.settings().shading = o.shading == "flat"    ? ShadingMode::Flat
                               : o.shading == "phong" ? ShadingMode::Phong
                                                      : ShadingMode::Gouraud;
    if (o.image_width > 0 && o.image_height > 0) {
        p.settings().width = o.image_width;
        p.settings().height = o.image_height;
    }
}

// The player as the command line asks: the grain, the step, the inspected pixel, the view,
// the zoom.
void setup_player(AppState& s, const RunOptions& o) {
    PlayerUi& ui = s.player;
    Player& p = *ui.player;
    const auto fail = [&](const std::string& m) {
        ui.message = m;
        std::fprintf(stderr, "shadelab app: %s\n", m.c_str());
    };
    if (p.empty()) return;
    if (!o.grain.empty()) {
        if (auto g = parse_grain(o.grain))
            ui.grain = *g;
        else
            fail("--grain " + o.grain +
                 ": expected object, normal, vertex, triangle, scanline or pixel");
    }
    if (!o.seek.empty()) {
        try {
            seek_by_text(p, o.seek);
        } catch (const std::exception& e) {
            fail(e.what());
        }
    }
    int x = 0, y = 0;
    if (!o.inspect.empty() && std::sscanf(o.inspect.c_str(), "%d,%d", &x, &y) == 2) {
        ui.inspect_x = x;
        ui.inspect_y = y;
    }
    const struct {
        const char* name;
        PlayerView view;
    } views[] = {{"inspector", PlayerView::Inspector},
                 {"parameters", PlayerView::Parameters},
                 {"normals", PlayerView::Normals},
                 {"lighting", PlayerView::Lighting},
                 {"compare", PlayerView::Compare}};
    for (const auto& v : views)
        if (o.view == v.name) {
            ui.view = v.view;
            ui.view_requested = true;
        }
    ui.playing = o.play;
    if (o.zoom > 0.0f) {
        ui.zoom = o.zoom;
        // Centred on what the step is about: the pixel, the scanline's span, the triangle.
        const StepPlace at = p.place();
        const Trace& t = p.trace();
        if (at.pixel != kNone) {
            const PixelPlace pp = locate_pixel(t, at.pixel);
            ui.pan_x = float(pp.x) + 0.5f;
            ui.pan_y = float(pp.y) + 0.5f;
        } else if (at.scanline != kNone) {
            ui.pan_x = 0.5f * (t.scanlines[at.scanline].x_a + t.scanlines[at.scanline].x_b);
            ui.pan_y = y_p(t.scanlines[at.scanline]);
        } else if (ui.inspect_x >= 0) {
            ui.pan_x = float(ui.inspect_x) + 0.5f;
            ui.pan_y = float(ui.inspect_y) + 0.5f;
        }
    }
}

// --bench-frames: scrub the whole trace one frame at a time, then change a parameter a few
// times; frame times from the start of a frame's work to the end of its drawing (glFinish).
struct BenchClock {
    static constexpr int kRetraces = 9;
    double open_ms = 0.0;
    std::uint64_t rss_before = 0, rss_after = 0;
    std::vector<double> scrub_ms, change_ms;
    std::vector<double> trace_ms;  // of change_ms: the render with its trace recorder
    std::vector<double> build_ms;  // of scrub_ms: the step's work and building the UI (CPU)
    void ui_built() {
        if (build_ms.size() < scrub_ms.size() + 1) build_ms.push_back(ms_since(t0));
    }
    std::chrono::steady_clock::time_point t0;
    void before_frame(AppState& s, int frame, int frames) {
        Player& p = *s.player.player;
        t0 = std::chrono::steady_clock::now();
        if (p.empty()) return;
        if (frame <= frames) {
            const std::uint64_t last = p.step_count() - 1;
            p.seek(frames > 1 ? last * std::uint64_t(frame - 1) / std::uint64_t(frames - 1) : last);
        } else if (p.has_scene() && !p.scene().materials.empty()) {
            float& n = p.scene().materials[0].n;  // n: 10 → 11 → 10 …, a re-trace each time
            n = (frame % 2) ? n + 1.0f : n - 1.0f;
            s.player.retrace_requested = true;
        }
    }
    bool after_frame(const AppState& s, int frame, int frames) {
        glFinish();
        const double ms = ms_since(t0);
        if (frame <= frames)
            scrub_ms.push_back(ms);
        else {
            change_ms.push_back(ms);
            trace_ms.push_back(s.player.player->last_trace_ms());
        }
        const bool can_change = s.player.player->has_scene();
        return frame >= frames + (can_change ? kRetraces : 0);
    }
    static double quantile(std::vector<double> v, double q) {
        if (v.empty()) return 0.0;
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
    }
    void report(const AppState& s, const RunOptions& o) const {
        const Player& p = *s.player.player;
        std::printf("bench: %s at %dx%d, %llu steps, trace %.1f MB\n", o.open.c_str(), p.width(),
                    p.height(), static_cast<unsigned long long>(p.step_count()),
                    p.empty() ? 0.0 : double(p.trace().byte_size()) / 1e6);
        std::printf("  open (read or trace, index, final image): %.1f ms\n", open_ms);
        // The first frames build the font atlas and the textures: left out.
        std::vector<double> scrub(scrub_ms.begin() + (scrub_ms.size() > 3 ? 3 : 0), scrub_ms.end());
        std::vector<double> built(build_ms.begin() + (build_ms.size() > 3 ? 3 : 0), build_ms.end());
        std::printf(
            "  scrubbing, %zu frames: median %.2f ms, p99 %.2f ms (seek and UI built on the CPU: "
            "median %.2f ms, p99 %.2f ms; the rest is drawing)\n",
            scrub.size(), quantile(scrub, 0.5), quantile(scrub, 0.99), quantile(built, 0.5),
            quantile(built, 0.99));
        if (!change_ms.empty())
            std::printf(
                "  parameter change (n) to redrawn frame, %zu times: median %.1f ms, max %.1f ms\n",
                change_ms.size(), quantile(change_ms, 0.5), quantile(change_ms, 1.0));
        if (!trace_ms.empty())
            std::printf("    of which the traced render: median %.1f ms\n",
                        quantile(trace_ms, 0.5));
        const double beyond = double(rss_after) - double(rss_before) -
                              (p.empty() ? 0.0 : double(p.trace().byte_size()));
        std::printf(
            "  resident memory: +%.1f MB on opening, of which %.1f MB beyond the trace's records\n",
            double(rss_after - rss_before) / 1e6, beyond / 1e6);
    }
};
}  // namespace

// --- [SECTION] run_app ---------------------------------------------------------------------
RunResult run_app(const RunOptions& o) {
    AppState s;
    // A lesson driven from the command line is opened and its drive checked before any
    // window: a step, an attempt or an answer it cannot take is an error (InputError) even
    // without a display. It keeps no progress: a scripted walk is not the student's.
    const bool driving = !o.lesson.empty() && o.lesson_drive.step > 0;
    std::string drive_log;
    if (driving) {
        open_lesson(s.lesson, o.lesson, s.player, {});
        check_drive(*s.lesson.lesson, o.lesson_drive, o.language);
        drive_log = step_heading(s.lesson, o.language) + "\n";
    }

    // Setup SDL: no display is a plain, expected outcome, reported to the caller.
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
        return {RunStatus::NoDisplay, "neither DISPLAY nor WAYLAND_DISPLAY is set"};
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0)
        return {RunStatus::NoDisplay, std::string("SDL_Init: ") + SDL_GetError()};
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, 0);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_Window* window = SDL_CreateWindow(
        "ShadeLab", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height,
        SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    if (!window) {
        RunResult r{RunStatus::NoDisplay, std::string("SDL_CreateWindow: ") + SDL_GetError()};
        SDL_Quit();
        return r;
    }
    SDL_GLContext gl = SDL_GL_CreateContext(window);
    if (!gl) {
        RunResult r{RunStatus::NoDisplay,
                    std::string("SDL_GL_CreateContext (OpenGL 3.3 core): ") + SDL_GetError()};
        SDL_DestroyWindow(window);
        SDL_Quit();
        return r;
    }
    SDL_GL_MakeCurrent(window, gl);
    SDL_GL_SetSwapInterval(o.screenshot.empty() && o.bench_frames == 0 ? 1 : 0);

    // Setup Dear ImGui: no imgui.ini in the working directory.
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    const ImGuiStyle base_style = ImGui::GetStyle();
    ImGui_ImplSDL2_InitForOpenGL(window, gl);
    ImGui_ImplOpenGL3_Init("#version 330");

    s.view.language = o.language;
    set_font_scale(s, o.font_scale);
    if (o.theta_deg >= 0.0f) s.explorer.theta_deg = std::min(o.theta_deg, 180.0f);
    if (o.scroll_to_figures) s.view.scroll_to_figures = 3;  // the layout settles in 2 frames
    const Fonts fonts{find_japanese_font(), find_symbol_font()};
    build_fonts(s, fonts, base_style);
    if (!s.japanese_font) std::fprintf(stderr, "shadelab app: %s\n", s.font_message.c_str());

    // The player: open, re-trace as asked, seek, inspect. Each failure is shown in the
    // window (and printed); the player keeps what it had.
    BenchClock bench;
    if (!o.open.empty()) {
        set_render_options(*s.player.player, o);
        bench.rss_before = resident_bytes();
        const auto t0 = std::chrono::steady_clock::now();
        if (o.compare.empty() && !o.open_label.empty()) {  // named (an exercise's reference)
            try {
                s.player.player->open_file(o.open, o.open_label);
            } catch (const std::exception& e) {
                s.player.message = e.what();
                std::fprintf(stderr, "shadelab app: %s\n", e.what());
            }
            s.tab = Tab::Player;
        } else if (o.compare.empty())
            open_in_player(s, o.open);
        else if (open_side_by_side(s, o.open, o.compare, o.open_label, o.compare_label))
            std::printf("side by side: %s\n",  // what the window's status line says, for logs
                        difference_summary(*s.player.pair, Language::English).c_str());
        bench.open_ms = ms_since(t0);
        bench.rss_after = resident_bytes();
    }
    if (!o.lesson.empty() && !driving) {
        try {
            open_lesson(s.lesson, o.lesson, s.player, lessons::progress_file());
            s.tab = Tab::Player;
        } catch (const std::exception& e) {
            s.player.message = e.what();
            std::fprintf(stderr, "shadelab app: %s\n", e.what());
        }
    }
    if (driving) s.tab = Tab::Player;
    setup_player(s, o);
    if (o.first_difference && s.player.pair)
        player_shortcut(s.player, int(Shortcut::FirstDifference));
    if (!o.message.empty()) {  // said by the caller (why a side is missing): shown first
        s.tab = Tab::Player;
        s.player.message =
            s.player.message.empty() ? o.message : o.message + "\n" + s.player.message;
        std::fprintf(stderr, "shadelab app: %s\n", o.message.c_str());
    }

    // Measuring and screenshots: the pointer out of the way (no hover, no tooltip).
    if (!o.screenshot.empty() || o.bench_frames > 0)
        SDL_WarpMouseInWindow(window, o.width - 1, o.height - 1);
    RunResult result;
    auto last_frame = std::chrono::steady_clock::now();
    const int frames = std::max(o.frames, 1);
    bool driven = !driving;  // the drive is done: the screenshot's frames count from then
    int settled = 0;         // frames drawn since
    for (int frame = 1; !s.quit; ++frame) {
        // Events: ImGui first; the shortcuts only when no text field has the keyboard.
        SDL_Event ev;
        while (SDL_PollEvent(&ev)) {
            ImGui_ImplSDL2_ProcessEvent(&ev);
            if (ev.type == SDL_QUIT) s.quit = true;
            if (ev.type == SDL_WINDOWEVENT && ev.window.event == SDL_WINDOWEVENT_CLOSE &&
                ev.window.windowID == SDL_GetWindowID(window))
                s.quit = true;
            if (ev.type == SDL_KEYDOWN && !io.WantTextInput)
                if (auto k = shortcut_for(ev.key.keysym); k && (ev.key.repeat == 0 || repeats(*k)))
                    apply_shortcut(s, *k, any_popup_open());
            if (ev.type == SDL_DROPFILE && ev.drop.file) {  // a scene or trace dropped on us
                open_in_player(s, ev.drop.file);
                SDL_free(ev.drop.file);
            }
        }
        if (s.quit) break;
        // Full screen as the view asks (F11, Esc).
        const bool is_full = (SDL_GetWindowFlags(window) & SDL_WINDOW_FULLSCREEN_DESKTOP) ==
                             SDL_WINDOW_FULLSCREEN_DESKTOP;
        if (is_full != s.view.full_screen)
            SDL_SetWindowFullscreen(window, s.view.full_screen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
        if (s.fonts_dirty) {
            build_fonts(s, fonts, base_style);
            ImGui_ImplOpenGL3_DestroyFontsTexture();
            ImGui_ImplOpenGL3_CreateFontsTexture();
        }

        const auto now = std::chrono::steady_clock::now();
        advance_player(s, std::chrono::duration<double>(now - last_frame).count());
        last_frame = now;
        if (o.bench_frames > 0) bench.before_frame(s, frame, o.bench_frames);
        // The lesson's drive: one action a frame, as a student pressing the buttons, so each
        // step is drawn on its way.
        if (!driven) {
            try {
                driven = !drive_step(s.lesson, o.lesson_drive, s.player, o.language, &drive_log);
            } catch (const std::exception& e) {
                result = {RunStatus::Failed, e.what(), "--lesson-step"};
                break;
            }
            std::fputs(drive_log.c_str(), stdout);
            drive_log.clear();
        }
        settled += driven ? 1 : 0;

        // Frame: the panels in order.
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        ImGui::NewFrame();
        apply_frame_requests(s);
        draw_main_menu(s);
        if (s.tab == Tab::Player)
            draw_player(s);
        else
            draw_local_model_explorer(s);
        if (s.tab == Tab::Player && s.lesson.lesson) draw_lesson(s);
        draw_shortcuts_window(s);
        ImGui::Render();
        if (o.bench_frames > 0 && frame <= o.bench_frames) bench.ui_built();

        // Rendering.
        int w = 0, h = 0;
        SDL_GL_GetDrawableSize(window, &w, &h);
        glViewport(0, 0, w, h);
        glClearColor(0.08f, 0.08f, 0.10f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        // Screenshot mode: read the back buffer (rows bottom-up) after `frames` frames.
        if (!o.screenshot.empty() && settled >= frames) {
            std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
            const std::filesystem::path dir = std::filesystem::path(o.screenshot).parent_path();
            std::error_code ec;
            if (!dir.empty()) std::filesystem::create_directories(dir, ec);
            if (!write_png_bottom_up(o.screenshot, w, h, rgba))
                result = {RunStatus::Failed, o.screenshot + ": cannot write the PNG file"};
            s.quit = true;
        }
        SDL_GL_SwapWindow(window);
        if (o.bench_frames > 0 && bench.after_frame(s, frame, o.bench_frames)) s.quit = true;
    }
    if (o.bench_frames > 0) bench.report(s, o);

    // Cleanup.
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return result;
}

}  // namespace shadelab::app
