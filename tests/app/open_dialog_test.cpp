// File → Open: paths resolved as the command line resolves them (formats::resolve_input_path:
// "lessons/…" from the working directory, else from the project), and the dialog in ImGui's
// headless frames: it starts in the project's lessons/scenes, lists the lessons with their
// titles, opens a typed path on Return (from another working directory too), keeps a bad
// path's message in the dialog, and opens a lesson as a lesson.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <imgui.h>

#include "app/support/headless.h"
#include "app/support/scratch.h"
#include "shadelab/app/app.h"
#include "shadelab/formats/project_files.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using testing::ScratchDir;

namespace {

const fs::path kSource = SHADELAB_SOURCE_DIR;

// The working directory changed for a scope.
struct InDirectory {
    fs::path before = fs::current_path();
    explicit InDirectory(const fs::path& dir) { fs::current_path(dir); }
    ~InDirectory() { fs::current_path(before); }
};

// Types `text` into the focused field, then presses Return, a frame each.
void type_and_return(AppState& s, const std::string& text) {
    ImGuiIO& io = ImGui::GetIO();
    testing::headless_frame(s);  // the field takes the keyboard focus asked on opening
    io.AddInputCharactersUTF8(text.c_str());
    testing::headless_frame(s);
    testing::press_return(s);
}

}  // namespace

TEST_CASE("Input paths: lessons/… from the working directory, else from the project",
          "[app][open]") {
    const ScratchDir project("resolve-project"), elsewhere("resolve-cwd");
    fs::create_directories(project.path / "lessons/scenes");
    std::ofstream(project.path / "lessons/scenes/x.json") << "{}";
    fs::create_directories(project.path / "lessons/lessons");
    const InDirectory cwd(elsewhere.path);
    // Not in the working directory: the project's.
    CHECK(formats::resolve_input_path("lessons/scenes/x.json", project.path) ==
          (project.path / "lessons/scenes/x.json").string());
    // In the working directory: that one, as given.
    fs::create_directories("lessons/scenes");
    std::ofstream("lessons/scenes/x.json") << "{}";
    CHECK(formats::resolve_input_path("lessons/scenes/x.json", project.path) ==
          "lessons/scenes/x.json");
    // Missing in both, a folder, or not under lessons/: unchanged (the reader says what).
    CHECK(formats::resolve_input_path("lessons/scenes/none.json", project.path) ==
          "lessons/scenes/none.json");
    CHECK(formats::resolve_input_path("lessons/lessons", project.path) == "lessons/lessons");
    std::ofstream(project.path / "y.json") << "{}";
    CHECK(formats::resolve_input_path("y.json", project.path) == "y.json");
    // The build's own project: the shipped scene from anywhere.
    fs::remove_all("lessons");
    CHECK(formats::resolve_input_path("lessons/scenes/single_triangle.json") ==
          (kSource / "lessons/scenes/single_triangle.json").string());
    CHECK(formats::lessons_folder("scenes") == kSource / "lessons/scenes");
}

TEST_CASE("File → Open starts in the project's scenes, lists the lessons, opens on Return",
          "[app][open][imgui]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    const ScratchDir elsewhere("open-cwd");
    const InDirectory cwd(elsewhere.path);  // no lessons/ here: the project's are found
    s.player.open_dialog = true;
    s.tab = Tab::Player;
    testing::headless_frame(s);
    CHECK(any_popup_open());
    CHECK(fs::path(s.player.dialog_dir) == kSource / "lessons/scenes");
    // The lessons, by section and title (in the view's first language), each its file.
    REQUIRE(s.player.dialog_lessons.size() >= 15);
    bool gouraud = false;
    for (const auto& [file, title] : s.player.dialog_lessons) {
        CHECK(fs::path(file).parent_path() == kSource / "lessons/lessons");
        if (fs::path(file).filename() == "10_gouraud_triangle.json") {
            gouraud = true;
            CHECK(title == "4.4.2  グーローシェーディング: 1 つの三角形の走査線補間");
        }
    }
    CHECK(gouraud);
    // A path the command line resolves, typed into the field (focused on opening) + Return.
    type_and_return(s, "lessons/scenes/single_triangle.json");
    CHECK_FALSE(any_popup_open());
    CHECK(s.player.message.empty());
    REQUIRE_FALSE(s.player.player->empty());
    CHECK(s.player.player->label() == (kSource / "lessons/scenes/single_triangle.json").string());
    CHECK(s.player.player->width() == 48);
    // A bad path: the dialog stays open with the reader's words; the player keeps its file.
    s.player.open_dialog = true;
    testing::headless_frame(s);
    REQUIRE(any_popup_open());
    type_and_return(s, "lessons/scenes/no_such.json");
    CHECK(any_popup_open());
    CHECK_THAT(s.player.dialog_message, Contains("lessons/scenes/no_such.json"));
    CHECK(s.player.player->width() == 48);
}

TEST_CASE("Opening a lesson file opens it as a lesson; a scene closes it", "[app][open]") {
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    const ScratchDir home("open-home");
    setenv("XDG_DATA_HOME", home.path.c_str(), 1);  // no one's own progress file
    CHECK(is_lesson_file(kSource / "lessons/lessons/10_gouraud_triangle.json"));
    CHECK_FALSE(is_lesson_file(kSource / "lessons/scenes/single_triangle.json"));
    REQUIRE(open_path(s, "lessons/scenes/single_triangle.json"));
    CHECK_FALSE(s.player.bookmarks.file.empty());
    REQUIRE(open_path(s, "lessons/lessons/10_gouraud_triangle.json"));
    CHECK(s.player.bookmarks.file.empty());  // a lesson's steps keep no bookmarks
    REQUIRE(s.lesson.lesson);
    CHECK(s.lesson.lesson->id == "10_gouraud_triangle");
    CHECK(s.tab == Tab::Player);
    CHECK(s.player.player->width() == 48);  // the lesson's scene, at its first step
    REQUIRE(open_path(s, "lessons/scenes/four_spheres.json"));
    CHECK_FALSE(s.lesson.lesson);
    CHECK_FALSE(s.player.conceal);
    unsetenv("XDG_DATA_HOME");
}
