// The visualizer's frame loop (SDL2 + OpenGL 3.3 core + Dear ImGui 1.86), its menu, the
// keyboard shortcuts and the font atlas. Panels live in their own files.
// Index: [SECTION] shortcuts · [SECTION] menu and help · [SECTION] fonts · [SECTION] run_app
#include "shadelab/app/app.h"

#include <algorithm>
#include <cmath>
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
            return Shortcut::FullScreen;
        case SDLK_ESCAPE:
            return Shortcut::Escape;
        default:
            return std::nullopt;
    }
}

}  // namespace

// --- [SECTION] run_app ---------------------------------------------------------------------
RunResult run_app(const RunOptions& o) {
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
    SDL_GL_SetSwapInterval(o.screenshot.empty() ? 1 : 0);

    // Setup Dear ImGui: no imgui.ini in the working directory.
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    const ImGuiStyle base_style = ImGui::GetStyle();
    ImGui_ImplSDL2_InitForOpenGL(window, gl);
    ImGui_ImplOpenGL3_Init("#version 330");

    AppState s;
    s.view.language = o.language;
    set_font_scale(s, o.font_scale);
    if (o.theta_deg >= 0.0f) s.explorer.theta_deg = std::min(o.theta_deg, 180.0f);
    if (o.scroll_to_figures) s.view.scroll_to_figures = 3;  // the layout settles in 2 frames
    const Fonts fonts{find_japanese_font(), find_symbol_font()};
    build_fonts(s, fonts, base_style);

    RunResult result;
    const int frames = std::max(o.frames, 1);
    for (int frame = 1; !s.quit; ++frame) {
        // Events: ImGui first; the shortcuts only when no text field has the keyboard.
        SDL_Event ev;
        while (SDL_PollEvent(&ev)) {
            ImGui_ImplSDL2_ProcessEvent(&ev);
            if (ev.type == SDL_QUIT) s.quit = true;
            if (ev.type == SDL_WINDOWEVENT && ev.window.event == SDL_WINDOWEVENT_CLOSE &&
                ev.window.windowID == SDL_GetWindowID(window))
                s.quit = true;
            if (ev.type == SDL_KEYDOWN && !io.WantTextInput && ev.key.repeat == 0)
                if (auto k = shortcut_for(ev.key.keysym)) apply_shortcut(s, *k, any_popup_open());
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

        // Frame: the panels in order.
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplSDL2_NewFrame();
        ImGui::NewFrame();
        apply_frame_requests(s);
        draw_main_menu(s);
        draw_local_model_explorer(s);
        draw_shortcuts_window(s);
        ImGui::Render();

        // Rendering.
        int w = 0, h = 0;
        SDL_GL_GetDrawableSize(window, &w, &h);
        glViewport(0, 0, w, h);
        glClearColor(0.08f, 0.08f, 0.10f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        // Screenshot mode: read the back buffer (rows bottom-up) after `frames` frames.
        if (!o.screenshot.empty() && frame >= frames) {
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
    }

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
