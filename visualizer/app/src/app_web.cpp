// The visualizer's frame loop in the browser (Emscripten): a WebGL 2 context on the page's
// canvas through html5.h (no GLFW, no SDL), the browser's mouse, touch, wheel and keys fed to
// Dear ImGui 1.86, the same panels (draw_frame) drawn by the same OpenGL 3 backend. Around
// them what a page adds: the address (web_address.h) opening a lesson step or a scene and
// following what is shown, the progress kept in localStorage, the language of the browser,
// links for what needs the desktop, and a text dump of the frame for the page's tests.
// The page itself is visualizer/app/web/ (index.html, page.js); docs/web.md.
#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // the test engine's item hooks, the log: the page's text dump
#include <nlohmann/json.hpp>

#include "app_run.h"
#include "gpu_opengl.h"
#include "shadelab/app/web_address.h"
#include "shadelab/course/progress.h"

namespace fs = std::filesystem;

// --- [SECTION] the page's JavaScript ----------------------------------------------------------
// Strings handed to C++ are malloc'd UTF-8 (freed by the caller).
EM_JS(char*, page_string, (int what), {
    var s = "";
    if (what == 0) s = location.search;
    if (what == 1) s = (navigator.language || "en");
    if (what == 2) s = localStorage.getItem("shadelab-progress") || "";
    if (what == 3) s = location.origin + location.pathname;
    var n = lengthBytesUTF8(s) + 1;
    var p = _malloc(n);
    stringToUTF8(s, p, n);
    return p;
});
EM_JS(void, page_store_progress, (const char* text),
      { localStorage.setItem("shadelab-progress", UTF8ToString(text)); });
EM_JS(void, page_set_address, (const char* query),
      { history.replaceState(null, "", location.pathname + UTF8ToString(query)); });
EM_JS(void, page_copy, (const char* text), {
    var t = UTF8ToString(text);
    if (navigator.clipboard) navigator.clipboard.writeText(t).catch(function(){});
});
EM_JS(void, page_open, (const char* url), { window.open(UTF8ToString(url), "_blank"); });
EM_JS(void, page_event, (const char* name, const char* json), {
    if (Module.shadelabEvent) Module.shadelabEvent(UTF8ToString(name), UTF8ToString(json));
});

namespace shadelab::app {

namespace {

constexpr const char* kLessonDir = "/lessons/lessons";
constexpr const char* kSceneDir = "/lessons/scenes";
// Where the desktop-only features are described: the docs beside the page (scripts/web.sh).
constexpr const char* kDocsBase = "docs/";

std::string take(char* s) {
    std::string out = s ? s : "";
    std::free(s);
    return out;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> files_in(const char* dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

// --- [SECTION] input: the browser's events, queued ---------------------------------------
// ImGui 1.86 reads the input's state once a frame: a press and a release within one frame
// would be lost (a tap, a quick click, a key typed by a test). The events wait in a queue and
// each frame takes them up to the first change of a button or a key.
struct InputEvent {
    enum Kind { Pos, Button, Wheel, Char, Key } kind = Pos;
    float x = 0.0f, y = 0.0f;  // Pos: CSS pixels; Wheel: steps
    int code = 0;              // Button: 0 left, 1 right, 2 middle; Key: keyCode; Char: code point
    bool down = false;
    bool shift = false, ctrl = false, alt = false, super = false;
    std::optional<Shortcut> shortcut;  // Key (down): the shortcut it is, if no text field types
};

InputEvent event(InputEvent::Kind kind, float x = 0.0f, float y = 0.0f) {
    InputEvent e;
    e.kind = kind;
    e.x = x;
    e.y = y;
    return e;
}

struct Web {
    AppState s;
    FontFaces fonts;
    ImGuiStyle base_style;
    run::BenchClock bench;
    RunOptions options;
    std::deque<InputEvent> events;
    int frame = 0;
    int fb_w = 0, fb_h = 0;
    float dpr = 1.0f;
    std::chrono::steady_clock::time_point last;
    std::string address;                   // the query last written to the address bar
    std::string progress;                  // the progress file's text last stored
    std::string link_shown;                // the link the "copy link" popup shows
    double main_ms = 0.0, fonts_ms = 0.0;  // ms since the page's start: main; the atlas's build
    bool dump_requested = false, dumping = false;
    std::string dump_text;      // the frame's text, window by window (ImGui's log)
    nlohmann::json dump_items;  // the labelled widgets and their places
};
Web* web = nullptr;

std::optional<Shortcut> shortcut_for(const EmscriptenKeyboardEvent& e) {
    if (e.ctrlKey || e.altKey || e.metaKey) return std::nullopt;
    const std::string key = e.key;
    if (key == "l" || key == "L") return Shortcut::Language;
    if (key == "+" || key == "=") return Shortcut::Larger;
    if (key == "-") return Shortcut::Smaller;
    if (key == "0") return Shortcut::ResetSize;
    if (key == "F1") return Shortcut::Help;
    if (key == "F11" || key == "f" || key == "F") return Shortcut::FullScreen;
    if (key == " ") return Shortcut::PlayPause;
    if (key == "ArrowRight") return e.shiftKey ? Shortcut::CoarserForward : Shortcut::StepForward;
    if (key == "ArrowLeft") return e.shiftKey ? Shortcut::CoarserBack : Shortcut::StepBack;
    if (key == "PageDown") return Shortcut::PageForward;  // a presenter's clicker
    if (key == "PageUp") return Shortcut::PageBack;
    if (key == "p" || key == "P") return Shortcut::Present;
    if (key == "z" || key == "Z") return Shortcut::ZoomToStep;
    if (key == "Home") return Shortcut::First;
    if (key == "End") return Shortcut::Last;
    if (key == "d" || key == "D") return Shortcut::FirstDifference;
    if (key == "Escape") return Shortcut::Escape;
    if (key == "n" || key == "N") return Shortcut::NewNumbers;
    if (key == "b" || key == "B") return Shortcut::Bookmark;
    if (key == "]") return Shortcut::NextBookmark;
    if (key == "[") return Shortcut::PreviousBookmark;
    return std::nullopt;
}

// One code point of UTF-8, or 0 (a named key: "Enter", "ArrowLeft").
unsigned single_code_point(const char* s) {
    const auto* u = reinterpret_cast<const unsigned char*>(s);
    if (!u[0]) return 0;
    int n = u[0] < 0x80         ? 1
            : (u[0] >> 5) == 6  ? 2
            : (u[0] >> 4) == 14 ? 3
            : (u[0] >> 3) == 30 ? 4
                                : 0;
    if (n == 0 || std::strlen(s) != std::size_t(n)) return 0;
    unsigned c = n == 1 ? u[0] : u[0] & (0x7F >> n);
    for (int i = 1; i < n; ++i) c = (c << 6) | (u[i] & 0x3F);
    return c;
}

EM_BOOL on_key(int type, const EmscriptenKeyboardEvent* e, void*) {
    InputEvent ev = event(InputEvent::Key);
    ev.code = int(e->keyCode);
    ev.down = type == EMSCRIPTEN_EVENT_KEYDOWN;
    ev.shift = e->shiftKey, ev.ctrl = e->ctrlKey, ev.alt = e->altKey, ev.super = e->metaKey;
    if (ev.down && !e->repeat) ev.shortcut = shortcut_for(*e);
    if (ev.down && e->repeat)  // the arrows step again while held
        if (auto k = shortcut_for(*e); k && run::repeats(*k)) ev.shortcut = k;
    web->events.push_back(ev);
    if (ev.down && !e->ctrlKey && !e->metaKey)
        if (const unsigned c = single_code_point(e->key)) {
            InputEvent ch = event(InputEvent::Char);
            ch.code = int(c);
            web->events.push_back(ch);
        }
    // The browser keeps Ctrl and Cmd (copy, reload, its own zoom); the page takes the rest.
    return !(e->ctrlKey || e->metaKey);
}

EM_BOOL on_mouse(int type, const EmscriptenMouseEvent* e, void*) {
    web->events.push_back(event(InputEvent::Pos, float(e->clientX), float(e->clientY)));
    if (type == EMSCRIPTEN_EVENT_MOUSEDOWN || type == EMSCRIPTEN_EVENT_MOUSEUP) {
        InputEvent b = event(InputEvent::Button);
        b.code = e->button == 2 ? 1 : e->button == 1 ? 2 : 0;
        b.down = type == EMSCRIPTEN_EVENT_MOUSEDOWN;
        web->events.push_back(b);
    }
    return type != EMSCRIPTEN_EVENT_MOUSEMOVE;
}

EM_BOOL on_wheel(int, const EmscriptenWheelEvent* e, void*) {
    const float unit = e->deltaMode == DOM_DELTA_PIXEL  ? 100.0f
                       : e->deltaMode == DOM_DELTA_LINE ? 3.0f
                                                        : 1.0f;
    web->events.push_back(
        event(InputEvent::Wheel, -float(e->deltaX) / unit, -float(e->deltaY) / unit));
    return true;
}

// One finger is the left button; two move as a wheel (scrolling a panel); lifting the last
// finger moves the pointer away, so nothing stays hovered.
EM_BOOL on_touch(int type, const EmscriptenTouchEvent* e, void*) {
    static float last_x = 0.0f, last_y = 0.0f;
    if (e->numTouches >= 2 && type == EMSCRIPTEN_EVENT_TOUCHMOVE) {
        const float x = float(e->touches[0].clientX), y = float(e->touches[0].clientY);
        web->events.push_back(event(InputEvent::Wheel, (x - last_x) / 40.0f, (y - last_y) / 40.0f));
        last_x = x, last_y = y;
        return true;
    }
    const EmscriptenTouchPoint& t = e->touches[0];
    last_x = float(t.clientX), last_y = float(t.clientY);
    web->events.push_back(event(InputEvent::Pos, last_x, last_y));
    if (type == EMSCRIPTEN_EVENT_TOUCHSTART || type == EMSCRIPTEN_EVENT_TOUCHEND ||
        type == EMSCRIPTEN_EVENT_TOUCHCANCEL) {
        InputEvent b = event(InputEvent::Button);
        b.down = type == EMSCRIPTEN_EVENT_TOUCHSTART;
        web->events.push_back(b);
        if (!b.down) web->events.push_back(event(InputEvent::Pos, -FLT_MAX, -FLT_MAX));
    }
    return true;
}

// This frame's share of the queue (up to the first change of a button or a key).
void take_events(Web& w) {
    ImGuiIO& io = ImGui::GetIO();
    while (!w.events.empty()) {
        const InputEvent ev = w.events.front();
        w.events.pop_front();
        switch (ev.kind) {
            case InputEvent::Pos:
                io.MousePos = ImVec2(ev.x, ev.y);
                break;
            case InputEvent::Wheel:
                io.MouseWheelH += ev.x;
                io.MouseWheel += ev.y;
                break;
            case InputEvent::Char:
                if (ev.code >= 32 && ev.code != 127) io.AddInputCharacter(unsigned(ev.code));
                break;
            case InputEvent::Button:
                io.MouseDown[ev.code] = ev.down;
                return;
            case InputEvent::Key:
                if (ev.code >= 0 && ev.code < int(IM_ARRAYSIZE(io.KeysDown)))
                    io.KeysDown[ev.code] = ev.down;
                io.KeyShift = ev.shift, io.KeyCtrl = ev.ctrl, io.KeyAlt = ev.alt;
                io.KeySuper = ev.super;
                if (ev.shortcut && !io.WantTextInput)
                    apply_shortcut(w.s, *ev.shortcut, any_popup_open());
                return;
        }
    }
}

void map_keys() {
    ImGuiIO& io = ImGui::GetIO();
    const std::pair<ImGuiKey_, int> keys[] = {
        {ImGuiKey_Tab, 9},          {ImGuiKey_LeftArrow, 37}, {ImGuiKey_RightArrow, 39},
        {ImGuiKey_UpArrow, 38},     {ImGuiKey_DownArrow, 40}, {ImGuiKey_PageUp, 33},
        {ImGuiKey_PageDown, 34},    {ImGuiKey_Home, 36},      {ImGuiKey_End, 35},
        {ImGuiKey_Insert, 45},      {ImGuiKey_Delete, 46},    {ImGuiKey_Backspace, 8},
        {ImGuiKey_Space, 32},       {ImGuiKey_Enter, 13},     {ImGuiKey_Escape, 27},
        {ImGuiKey_KeyPadEnter, 13}, {ImGuiKey_A, 65},         {ImGuiKey_C, 67},
        {ImGuiKey_V, 86},           {ImGuiKey_X, 88},         {ImGuiKey_Y, 89},
        {ImGuiKey_Z, 90},
    };
    for (const auto& [k, code] : keys) io.KeyMap[k] = code;
}

// --- [SECTION] the text dump ----------------------------------------------------------------
// ImGui's log, turned on before each window (draw_frame's before_window): each window's End
// hands its text to the clipboard function, which the dump takes instead.
void start_log() {
    if (web->dumping && !ImGui::GetCurrentContext()->LogEnabled) ImGui::LogToClipboard(-1);
}

void set_clipboard(void*, const char* text) {
    if (web->dumping) {
        web->dump_text += text;
        web->dump_text += "\n";
    } else {
        page_copy(text);
    }
}
const char* get_clipboard(void*) {
    return "";  // the browser's clipboard is read asynchronously only: nothing to paste
}

// --- [SECTION] the page's menu: lessons, scenes, the link, what needs the desktop ----------
void open_lesson_file(AppState& s, const std::string& file) {
    try {
        open_student_lesson(s.lesson, file, s.player);
        s.tab = Tab::Player;
    } catch (const std::exception& e) {
        s.player.message = e.what();
        std::fprintf(stderr, "shadelab app: %s\n", e.what());
    }
}

std::string link_to(const std::string& query) {
    return take(page_string(3)) + query;
}

void draw_page_menu(AppState& s, Language lang) {
    static std::vector<std::string> lessons = files_in(kLessonDir);
    static std::vector<std::string> scenes = files_in(kSceneDir);
    bool open_link = false;
    if (ImGui::BeginMenu(pick(lang, "Page", "ページ").c_str())) {
        if (ImGui::BeginMenu(pick(lang, "Lessons", "レッスン").c_str())) {
            for (const std::string& f : lessons)
                if (ImGui::MenuItem(fs::path(f).stem().string().c_str()))
                    open_lesson_file(s, std::string(kLessonDir) + "/" + f);
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu(pick(lang, "Scenes", "シーン").c_str())) {
            for (const std::string& f : scenes)
                if (ImGui::MenuItem(fs::path(f).stem().string().c_str())) {
                    s.lesson = LessonSession{};
                    open_in_player(s, std::string(kSceneDir) + "/" + f);
                }
            ImGui::EndMenu();
        }
        if (ImGui::MenuItem(
                pick(lang, "Copy link to this step", "このステップへのリンクをコピー").c_str())) {
            web->link_shown = link_to(to_query(address_of(s)));
            page_copy(web->link_shown.c_str());
            open_link = true;
        }
        ImGui::Separator();
        ImGui::TextDisabled("%s",
                            pick(lang, "On the desktop only:", "デスクトップ版のみ:").c_str());
        if (ImGui::MenuItem(pick(lang, "Figures and slides (shadelab figures)",
                                 "図とスライド (shadelab figures)")
                                .c_str()))
            page_open((std::string(kDocsBase) + "figures.md").c_str());
        if (ImGui::MenuItem(
                pick(lang, "Graded exercises (shadelab grade)", "採点つき演習 (shadelab grade)")
                    .c_str()))
            page_open((std::string(kDocsBase) + "exercises.md").c_str());
        ImGui::EndMenu();
    }
    if (open_link) ImGui::OpenPopup("###link");
    if (ImGui::BeginPopup("###link")) {
        ImGui::TextUnformatted(
            pick(lang, "Link to this step (copied):", "このステップへのリンク (コピー済み):")
                .c_str());
        ImGui::SetNextItemWidth(std::max(30.0f * ImGui::GetFontSize(),
                                         ImGui::CalcTextSize(web->link_shown.c_str()).x + 20.0f));
        ImGui::InputText("##url", web->link_shown.data(), web->link_shown.size() + 1,
                         ImGuiInputTextFlags_ReadOnly | ImGuiInputTextFlags_AutoSelectAll);
        ImGui::EndPopup();
    }
}

// --- [SECTION] the frame ----------------------------------------------------------------------
void sync_canvas(Web& w) {
    double css_w = 0, css_h = 0;
    emscripten_get_element_css_size("#canvas", &css_w, &css_h);
    const float dpr = float(emscripten_get_device_pixel_ratio());
    const int fb_w = std::max(1, int(css_w * dpr + 0.5)),
              fb_h = std::max(1, int(css_h * dpr + 0.5));
    if (fb_w != w.fb_w || fb_h != w.fb_h) {
        emscripten_set_canvas_element_size("#canvas", fb_w, fb_h);
        w.fb_w = fb_w, w.fb_h = fb_h;
    }
    if (dpr != w.dpr) {
        w.dpr = dpr;
        w.s.fonts_dirty = true;
    }
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(css_w), float(css_h));
    io.DisplayFramebufferScale =
        ImVec2(css_w > 0 ? float(fb_w / css_w) : 1.0f, css_h > 0 ? float(fb_h / css_h) : 1.0f);
}

// After the frame: the address bar follows what is shown, the progress goes to localStorage.
void sync_page(Web& w) {
    const std::string q = to_query(address_of(w.s));
    if (q != w.address && w.options.bench_frames == 0) {
        page_set_address(q.c_str());
        w.address = q;
    }
    if (!w.s.lesson.progress_path.empty()) {  // a small file, in memory: every frame
        const std::string text = read_text(w.s.lesson.progress_path);
        if (!text.empty() && text != w.progress) {
            page_store_progress(text.c_str());
            w.progress = text;
        }
    }
}

void frame() {
    Web& w = *web;
    const double frame_start = emscripten_get_now();
    ++w.frame;
    // A dump is of a frame drawn after all the input so far was taken: one frame later.
    w.dumping = w.dump_requested && w.events.empty();
    take_events(w);
    w.s.quit = false;  // a page is closed by its tab, not by Esc or Help → Quit
    EmscriptenFullscreenChangeEvent fsc{};
    if (emscripten_get_fullscreen_status(&fsc) == EMSCRIPTEN_RESULT_SUCCESS &&
        bool(fsc.isFullscreen) != w.s.view.full_screen) {
        if (w.s.view.full_screen)
            emscripten_request_fullscreen("#canvas", true);  // from the key's event
        else
            emscripten_exit_fullscreen();
    }
    sync_canvas(w);
    if (w.s.fonts_dirty) {
        const double t0 = emscripten_get_now();
        build_font_atlas(w.s, w.fonts, w.base_style, w.dpr);
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
        w.fonts_ms = emscripten_get_now() - t0;
    }
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - w.last).count();
    w.last = now;
    ImGui::GetIO().DeltaTime = float(std::clamp(dt, 1e-4, 0.25));
    advance_player(w.s, dt);
    const bool benching = w.options.bench_frames > 0;  // until the bench has reported
    if (benching) w.bench.before_frame(w.s, w.frame, w.options.bench_frames);

    if (w.dumping) {
        w.dump_requested = false;
        w.dump_text.clear();
        w.dump_items = nlohmann::json::array();
    }
    ImGui::GetCurrentContext()->TestEngineHookItems = w.dumping;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    draw_frame(w.s, start_log);
    if (w.dumping && ImGui::GetCurrentContext()->LogEnabled) ImGui::LogFinish();
    ImGui::Render();
    if (benching && w.frame <= w.options.bench_frames) w.bench.ui_built();
    gl::clear_frame(w.fb_w, w.fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (w.dumping) {
        w.dumping = false;
        ImGui::GetCurrentContext()->TestEngineHookItems = false;
        nlohmann::json d;
        d["text"] = w.dump_text;
        d["items"] = w.dump_items;
        d["address"] = to_query(address_of(w.s));
        d["language"] = std::string(to_string(effective_language(w.s)));
        d["tab"] = w.s.tab == Tab::Player ? "player" : "explorer";
        d["message"] = w.s.player.message + w.s.lesson.message;
        if (w.s.lesson.lesson) {
            d["lesson"] = {{"file", w.s.lesson.lesson->file},
                           {"step", w.s.lesson.step + 1},
                           {"reached", w.s.lesson.reached + 1},
                           {"summary", course::summary(w.s.lesson.progress, *w.s.lesson.lesson)}};
        }
        d["canvas"] = {{"width", w.fb_w}, {"height", w.fb_h}, {"dpr", w.dpr}};
        page_event("dump", d.dump().c_str());
    }
    if (w.frame == 1) {  // when the program started, and how long its first frame took
        nlohmann::json f;
        f["main_ms"] = w.main_ms;
        f["frame_ms"] = emscripten_get_now() - frame_start;
        f["fonts_ms"] = w.fonts_ms;
        page_event("first-frame", f.dump().c_str());
    }
    if (benching && w.bench.after_frame(w.s, w.frame, w.options.bench_frames)) {
        w.bench.report(w.s, w.options);
        w.options.bench_frames = 0;
        nlohmann::json b;
        b["scrub_ms"] = w.bench.scrub_ms;
        b["change_ms"] = w.bench.change_ms;
        b["build_ms"] = w.bench.build_ms;
        page_event("bench", b.dump().c_str());
    }
    sync_page(w);
}

// The launch as the address asks: a lesson (at a step: revealed up to it, as a lecturer's
// link shows it), or a scene at a step, or the explorer.
void launch(Web& w, const WebAddress& a) {
    RunOptions& o = w.options;
    o.bench_frames = a.bench;
    if (!a.lesson.empty()) {
        if (const auto f = lesson_file_for(files_in(kLessonDir), a.lesson))
            o.lesson = std::string(kLessonDir) + "/" + *f;
        else
            w.s.player.message = "lesson=" + a.lesson + ": no such lesson in " + kLessonDir;
    } else if (!a.scene.empty()) {
        o.open = std::string(kSceneDir) + "/" + a.scene + ".json";
        o.seek = a.seek;
    }
    run::launch(w.s, o, false, w.bench);
    if (w.s.lesson.lesson && a.step > 0) {
        const std::size_t k = std::min(a.step, w.s.lesson.lesson->steps.size()) - 1;
        w.s.lesson.reached = std::max(w.s.lesson.reached, k);
        go_to_step(w.s.lesson, k, w.s.player);
    }
    if (a.explorer) w.s.tab = Tab::Explorer;
}

}  // namespace

}  // namespace shadelab::app

// --- [SECTION] the test engine's item hooks (IMGUI_ENABLE_TEST_ENGINE, web build only) -----
// On for the frame of a dump: each labelled widget's label and place, in CSS pixels.
void ImGuiTestEngineHook_ItemAdd(ImGuiContext*, const ImRect&, ImGuiID) {}
void ImGuiTestEngineHook_ItemInfo(ImGuiContext* ctx, ImGuiID, const char* label,
                                  ImGuiItemStatusFlags) {
    using shadelab::app::web;
    if (!web || !web->dumping || !label) return;
    const ImRect r = ctx->LastItemData.Rect;
    web->dump_items.push_back({{"label", label},
                               {"x", r.Min.x},
                               {"y", r.Min.y},
                               {"w", r.GetWidth()},
                               {"h", r.GetHeight()},
                               {"window", ctx->CurrentWindow ? ctx->CurrentWindow->Name : ""}});
}
void ImGuiTestEngineHook_Log(ImGuiContext*, const char*, ...) {}
const char* ImGuiTestEngine_FindItemDebugLabel(ImGuiContext*, ImGuiID) {
    return nullptr;
}

// The page's tests ask for a dump: the next frame's text and widgets, to Module.shadelabEvent.
extern "C" EMSCRIPTEN_KEEPALIVE void shadelab_request_dump() {
    if (shadelab::app::web) shadelab::app::web->dump_requested = true;
}

int main() {
    using namespace shadelab;
    using namespace shadelab::app;
    web = new Web;
    Web& w = *web;
    w.main_ms = emscripten_get_now();

    // The progress the browser kept, where progress.h's file is ($HOME/.local/share/...).
    const fs::path progress = course::progress_file();
    if (const std::string kept = take(page_string(2)); !kept.empty() && !progress.empty()) {
        std::error_code ec;
        fs::create_directories(progress.parent_path(), ec);
        std::ofstream(progress, std::ios::binary) << kept;
        w.progress = kept;
    }

    EmscriptenWebGLContextAttributes attrs;
    emscripten_webgl_init_context_attributes(&attrs);
    attrs.majorVersion = 2;  // WebGL 2: OpenGL ES 3.0, ImGui's "#version 300 es"
    attrs.minorVersion = 0;
    attrs.alpha = false;
    attrs.antialias = false;
    attrs.depth = false;
    attrs.stencil = false;
    const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE gl = emscripten_webgl_create_context("#canvas", &attrs);
    if (gl <= 0) {
        std::fprintf(stderr, "shadelab: this browser gives no WebGL 2 context (%d)\n", int(gl));
        page_event("error", "{\"what\": \"no WebGL 2\"}");
        return 1;
    }
    emscripten_webgl_make_context_current(gl);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.BackendPlatformName = "shadelab_web (html5.h)";
    io.SetClipboardTextFn = set_clipboard;
    io.GetClipboardTextFn = get_clipboard;
    map_keys();
    ImGui::StyleColorsDark();
    w.base_style = ImGui::GetStyle();
    ImGui_ImplOpenGL3_Init("#version 300 es");
    static gl::OpenGlGpu gpu;
    w.s.player.gpu = &gpu;
    w.s.player.bookmarks_persist = false;  // the page's files are in memory (MEMFS)
    w.s.platform_menu = draw_page_menu;

    // The language: the address's, else the browser's (Japanese for ja-*, else English).
    std::vector<std::string> problems;
    const WebAddress a = parse_address(take(page_string(0)), &problems);
    for (const std::string& p : problems)
        std::fprintf(stderr, "shadelab: address: %s\n", p.c_str());
    const std::string browser = take(page_string(1));
    w.s.view.language =
        a.language ? *a.language
                   : (browser.rfind("ja", 0) == 0 ? Language::Japanese : Language::English);
    w.fonts = {{"/fonts/ipaexg.ttf", 0, "IPAexGothic"},
               {"/fonts/DejaVuSans.ttf", 0, "DejaVu Sans"}};
    w.s.fonts_dirty = true;  // built in the first frame, at the canvas's pixel ratio

    const char* canvas = "#canvas";
    emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, on_key);
    emscripten_set_keyup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, on_key);
    emscripten_set_mousedown_callback(canvas, nullptr, true, on_mouse);
    emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, on_mouse);
    emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, true, on_mouse);
    emscripten_set_wheel_callback(canvas, nullptr, true, on_wheel);
    emscripten_set_touchstart_callback(canvas, nullptr, true, on_touch);
    emscripten_set_touchmove_callback(canvas, nullptr, true, on_touch);
    emscripten_set_touchend_callback(canvas, nullptr, true, on_touch);
    emscripten_set_touchcancel_callback(canvas, nullptr, true, on_touch);

    launch(w, a);
    w.last = std::chrono::steady_clock::now();
    // The browser calls the frame at its refresh rate; main returns, the page lives on.
    emscripten_set_main_loop(frame, 0, false);
    return 0;
}
