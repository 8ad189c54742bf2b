// The visualizer's frame loop on the desktop (SDL2 + OpenGL 3.3 core + Dear ImGui 1.86) and
// SDL's keys as shortcuts; the browser's is app_web.cpp. The shortcuts are app_keys.cpp, the
// font atlas font_atlas.cpp, the menus app_menus.cpp, the launch as the command line asks
// app_launch.cpp, the bench clock app_bench.cpp (app_run.h), the GL calls gpu_opengl.cpp;
// panels live in their own files, and draw_frame (app_menus.cpp) calls them in order.
#include "shadelab/app/app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

#include "app_run.h"
#include "gpu_opengl.h"
#include "shadelab/app/fonts.h"
#include "shadelab/app/screenshot.h"

namespace shadelab::app {

// --- [SECTION] SDL's keys ------------------------------------------------------------------
namespace {

// The shortcut of a key press (none with Ctrl, Alt or the GUI key held).
std::optional<Shortcut> shortcut_for(const SDL_Keysym& k) {
    if ((k.mod & KMOD_CTRL) && !(k.mod & (KMOD_ALT | KMOD_GUI)) && k.sym == SDLK_s)
        return Shortcut::SaveBookmarks;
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
        case SDLK_PAGEDOWN:  // a presenter's clicker sends Page Down / Page Up
            return Shortcut::PageForward;
        case SDLK_PAGEUP:
            return Shortcut::PageBack;
        case SDLK_p:
            return Shortcut::Present;
        case SDLK_z:
            return Shortcut::ZoomToStep;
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
        case SDLK_b:
            return Shortcut::Bookmark;
        case SDLK_RIGHTBRACKET:
            return Shortcut::NextBookmark;
        case SDLK_LEFTBRACKET:
            return Shortcut::PreviousBookmark;
        default:
            return std::nullopt;
    }
}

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
    gl::OpenGlGpu gpu;  // the panels' textures
    s.player.gpu = &gpu;

    s.view.language = o.language;
    set_font_scale(s, o.font_scale);
    if (o.theta_deg >= 0.0f) s.explorer.theta_deg = std::min(o.theta_deg, 180.0f);
    if (o.scroll_to_figures) s.view.scroll_to_figures = 3;  // the layout settles in 2 frames
    const FontFaces fonts{find_japanese_font(), find_symbol_font()};
    build_font_atlas(s, fonts, base_style);
    if (!s.japanese_font) std::fprintf(stderr, "shadelab app: %s\n", s.font_message.c_str());

    // The player: open, re-trace as asked, seek, inspect. Each failure is shown in the
    // window (and printed); the player keeps what it had.
    run::BenchClock bench;
    run::launch(s, o, driving, bench);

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
                if (auto k = shortcut_for(ev.key.keysym);
                    k && (ev.key.repeat == 0 || run::repeats(*k)))
                    apply_shortcut(s, *k, any_popup_open());
            if (ev.type == SDL_DROPFILE && ev.drop.file) {  // a scene or trace dropped on us
                open_path(s, ev.drop.file);
                SDL_free(ev.drop.file);
            }
        }
        if (s.quit) may_quit(s);  // bookmarks not saved: not yet, the prompt asks (once)
        if (s.quit) break;
        // Full screen as the view asks (F11, Esc).
        const bool is_full = (SDL_GetWindowFlags(window) & SDL_WINDOW_FULLSCREEN_DESKTOP) ==
                             SDL_WINDOW_FULLSCREEN_DESKTOP;
        if (is_full != s.view.full_screen)
            SDL_SetWindowFullscreen(window, s.view.full_screen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
        if (s.fonts_dirty) {
            build_font_atlas(s, fonts, base_style);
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
        draw_frame(s);
        ImGui::Render();
        if (o.bench_frames > 0 && frame <= o.bench_frames) bench.ui_built();

        // Rendering.
        int w = 0, h = 0;
        SDL_GL_GetDrawableSize(window, &w, &h);
        gl::clear_frame(w, h, s.tab == Tab::Player);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        // Screenshot mode: read the back buffer (rows bottom-up) after `frames` frames.
        if (!o.screenshot.empty() && settled >= frames) {
            const std::vector<std::uint8_t> rgba = gl::read_frame(w, h);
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
