// A lecture's bookmarks: the file's round trip, its reader's errors (each naming the file,
// the JSON place and the problem), the writer refusing an input, the list's order and jumps;
// and in ImGui's headless frames, B marks the current step (named in the popup, the step's
// name by default, Return keeps it), Ctrl+S saves beside the scene, opening the scene again
// reads them back, ] and [ jump through them in order, presentation mode's heading names the
// bookmark, and quitting with bookmarks not saved asks once.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <imgui.h>

#include "app/support/headless.h"
#include "app/support/scratch.h"
#include "shadelab/app/app.h"
#include "shadelab/app/bookmarks.h"
#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using testing::ScratchDir;

namespace {

const fs::path kSource = SHADELAB_SOURCE_DIR;

// The message parse_bookmarks gives for `text` (labelled "b.json"), or "" when it reads.
std::string error_of(const std::string& text) {
    try {
        (void)parse_bookmarks(text, "b.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("Bookmarks: the file read back as written, one a line, in step order",
          "[app][bookmarks]") {
    const std::vector<Bookmark> marks = {
        {"I_a の補間 \"row 14\"", 5, "scanline y = 14 of triangle 0 of object 0"},
        {"P", 9, "pixel (20, 14)"}};
    const std::string text = bookmarks_json(marks);
    CHECK(text ==
          "{\n  \"shadelab_bookmarks\": 1,\n  \"bookmarks\": [\n"
          "    {\"at\":\"scanline y = 14 of triangle 0 of object 0\",\"name\":\"I_a の補間 "
          "\\\"row 14\\\"\",\"step\":5},\n"
          "    {\"at\":\"pixel (20, 14)\",\"name\":\"P\",\"step\":9}\n  ]\n}\n");
    CHECK(parse_bookmarks(text, "b.json") == marks);
    CHECK(parse_bookmarks(bookmarks_json({}), "b.json").empty());
    // Read in any order, kept in step order.
    const auto sorted = parse_bookmarks(
        R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "late", "step": 90, "at": "x"},
            {"name": "early", "step": 3, "at": "y"}]})",
        "b.json");
    REQUIRE(sorted.size() == 2);
    CHECK(sorted[0].name == "early");
    CHECK(sorted[1].step == 90);
    // Written through a temporary file: the result is whole, and read back.
    const ScratchDir dir("bookmarks-write");
    write_bookmarks(dir.path / "a.bookmarks.json", marks);
    CHECK(read_bookmarks(dir.path / "a.bookmarks.json") == marks);
    CHECK(bookmarks_file_for("lessons/scenes/four_spheres.json") ==
          "lessons/scenes/four_spheres.bookmarks.json");
    CHECK(bookmarks_file_for("out/t.sltrace") == "out/t.bookmarks.json");
}

TEST_CASE("Bookmarks: a bad file names the file, the place and the problem", "[app][bookmarks]") {
    CHECK(error_of(R"({"bookmarks": []})") ==
          "b.json: /shadelab_bookmarks: missing key, not a bookmarks file: expected "
          "\"shadelab_bookmarks\": 1");
    CHECK(error_of(R"({"shadelab_bookmarks": 2, "bookmarks": []})") ==
          "b.json: /shadelab_bookmarks: version 2 is newer than this build reads, expected at "
          "most 1");
    CHECK_THAT(error_of(R"({"shadelab_bookmarks": 1, "bookmarks": {}})"),
               Contains("b.json: /bookmarks:") && Contains("an array"));
    CHECK_THAT(error_of(R"({"shadelab_bookmarks": 1})"),
               Contains("b.json: /bookmarks:") && Contains("missing"));
    CHECK_THAT(
        error_of(
            R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "a", "step": -1, "at": ""}]})"),
        Contains("b.json: /bookmarks/0/step:") && Contains("-1"));
    CHECK_THAT(
        error_of(
            R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "a", "step": "12", "at": ""}]})"),
        Contains("b.json: /bookmarks/0/step:") && Contains("\"12\""));
    CHECK_THAT(
        error_of(R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "", "step": 1, "at": ""}]})"),
        Contains("b.json: /bookmarks/0/name:") && Contains("empty"));
    CHECK_THAT(
        error_of(R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "a", "stpe": 1, "at": ""}]})"),
        Contains("b.json: /bookmarks/0/stpe:") && Contains("did you mean \"step\""));
    CHECK(error_of(R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "a", "step": 4, "at": ""},
                      {"name": "b", "step": 4, "at": ""}]})") ==
          "b.json: /bookmarks/1/step: step 4 is bookmarked twice, also at /bookmarks/0/step: "
          "expected one bookmark per step");
    CHECK_THAT(error_of("{\"shadelab_bookmarks\": 1,\n \"bookmarks\": [}"),
               Contains("b.json") && Contains("2:"));
    CHECK_THAT(error_of("[1]"), Contains("b.json") && Contains("an object"));
    // A folder where the file should be; a step past the trace's end.
    const ScratchDir dir("bookmarks-bad");
    fs::create_directories(dir.path / "t.bookmarks.json");
    try {
        (void)read_bookmarks(dir.path / "t.bookmarks.json");
        FAIL("a directory was read");
    } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()),
                   Contains((dir.path / "t.bookmarks.json").string()) && Contains("directory"));
    }
    fs::copy_file(kSource / "lessons/scenes/single_triangle.json", dir.path / "s.json");
    std::ofstream(dir.path / "s.bookmarks.json")
        << R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "far", "step": 999999, "at": ""}]})";
    Player p;
    p.open_file(dir.path / "s.json");
    try {
        (void)load_bookmarks(dir.path / "s.json", p);
        FAIL("a step past the end was read");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              (dir.path / "s.bookmarks.json").string() +
                  ": the bookmark \"far\" is at step 999999, expected a step of " +
                  (dir.path / "s.json").string() + " (0.." + std::to_string(p.step_count() - 1) +
                  ")");
    }
    // Never written over a file read as an input.
    formats::note_input(dir.path / "s.json", "the scene file");
    CHECK_THROWS_WITH(write_bookmarks(dir.path / "s.json", {}),
                      Contains("is a scene file") && Contains("would replace it"));
    formats::forget_inputs();
}

TEST_CASE("Bookmarks: in step order, one per step, the jumps beside a step", "[app][bookmarks]") {
    Player p;
    p.open_file(kSource / "lessons/scenes/single_triangle.json");
    BookmarkList list;
    seek_by_text(p, "pixel 20,14");
    const std::uint64_t pixel = p.step_index();
    mark_step(list, p, "P");
    seek_by_text(p, "scanline 14");
    const std::uint64_t scan = p.step_index();
    mark_step(list, p, "row 14");
    REQUIRE(scan < pixel);
    REQUIRE(list.marks.size() == 2);
    CHECK(list.marks[0] == Bookmark{"row 14", scan, "scanline y = 14 of triangle 0 of object 0"});
    CHECK(list.marks[1] == Bookmark{"P", pixel, "pixel (20, 14)"});
    CHECK(list.unsaved);
    mark_step(list, p, "row fourteen");  // the same step: renamed, not doubled
    REQUIRE(list.marks.size() == 2);
    CHECK(list.marks[0].name == "row fourteen");
    CHECK(bookmark_beside(list, 0, 1) == 0);
    CHECK(bookmark_beside(list, scan, 1) == 1);
    CHECK(bookmark_beside(list, pixel, 1) == -1);
    CHECK(bookmark_beside(list, pixel, -1) == 0);
    CHECK(bookmark_beside(list, scan, -1) == -1);
    CHECK(bookmark_at(list, pixel) == 1);
    CHECK(bookmark_at(list, pixel + 1) == -1);
    p.seek(0);
    CHECK(go_to_bookmark(p, list.marks[1]).empty());
    CHECK(p.step_index() == pixel);
    // The scene changed under a bookmark: said, and the player at its step number.
    Bookmark moved = list.marks[1];
    moved.at = "pixel (21, 14)";
    CHECK_THAT(go_to_bookmark(p, moved),
               Contains("marked pixel (21, 14)") && Contains("now pixel (20, 14)"));
}

TEST_CASE(
    "Bookmarks not saved are never lost unasked: kept when another file opens, asked "
    "about from either tab, asked again after Esc",
    "[app][bookmarks][imgui]") {
    const ScratchDir dir("bookmarks-kept");
    const fs::path a = dir.path / "single_triangle.json", b = dir.path / "normal_fan.json";
    fs::copy_file(kSource / "lessons/scenes/single_triangle.json", a);
    fs::copy_file(kSource / "lessons/scenes/normal_fan.json", b);
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    s.view.language = Language::English;
    REQUIRE(open_in_player(s, a.string()));
    seek_by_text(*s.player.player, "pixel 20,14");
    mark_step(s.player.bookmarks, *s.player.player, "P");
    REQUIRE(s.player.bookmarks.unsaved);
    // Another file opened: the first file's bookmarks are written beside it first.
    REQUIRE(open_in_player(s, b.string()));
    const std::vector<Bookmark> kept = read_bookmarks(dir.path / "single_triangle.bookmarks.json");
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].name == "P");
    CHECK(kept[0].at == "pixel (20, 14)");
    CHECK(s.player.bookmarks.marks.empty());
    // Marks on the second file; a quit from the explorer's tab opens the prompt there too.
    s.player.player->seek(1);
    mark_step(s.player.bookmarks, *s.player.player, "first");
    s.tab = Tab::Explorer;
    s.quit = true;
    CHECK_FALSE(may_quit(s));
    testing::headless_frame(s);
    CHECK(any_popup_open());
    // Esc closes the prompt without an answer: the next quit asks again, it does not quit.
    s.close_popups = true;
    testing::headless_frame(s);
    testing::headless_frame(s);
    CHECK_FALSE(any_popup_open());
    s.quit = true;
    CHECK_FALSE(may_quit(s));
    CHECK(s.player.bookmarks.unsaved);
    CHECK_FALSE(fs::exists(dir.path / "normal_fan.bookmarks.json"));
    // A name longer than the popup's field ("x" and 100 × "あ", 301 bytes) is offered cut
    // before a character, never inside one: "x" and 84 whole characters, 253 bytes.
    s.quit = false;
    s.tab = Tab::Player;
    std::string long_name = "x";
    for (int i = 0; i < 100; ++i) long_name += "あ";
    mark_step(s.player.bookmarks, *s.player.player, long_name);
    apply_shortcut(s, Shortcut::Bookmark);
    testing::headless_frame(s);
    CHECK(std::string(s.player.bookmark_name.data()) == long_name.substr(0, 253));
}

TEST_CASE("Bookmarks in the page: kept while it is open, and Save says no file is written",
          "[app][bookmarks]") {
    const ScratchDir dir("bookmarks-page");
    const fs::path scene = dir.path / "single_triangle.json";
    fs::copy_file(kSource / "lessons/scenes/single_triangle.json", scene);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    s.player.bookmarks_persist = false;  // as app_web.cpp sets it
    REQUIRE(open_in_player(s, scene.string()));
    mark_step(s.player.bookmarks, *s.player.player, "P");
    CHECK_FALSE(save_bookmarks(s.player));
    CHECK_THAT(s.player.message, Contains("the page keeps bookmarks until it is reloaded"));
    keep_bookmarks(s.player);  // another file opening: nothing written either
    CHECK_FALSE(fs::exists(dir.path / "single_triangle.bookmarks.json"));
    CHECK(s.player.bookmarks.marks.size() == 1);
}

TEST_CASE("Bookmarks in the window: B names and marks, Ctrl+S saves, reopened, ] and [ jump",
          "[app][bookmarks][imgui]") {
    const ScratchDir dir("bookmarks-window");
    const fs::path scene = dir.path / "single_triangle.json";
    fs::copy_file(kSource / "lessons/scenes/single_triangle.json", scene);
    const testing::HeadlessImGui imgui(1280.0f, 800.0f);
    testing::RecordingGpu gpu;
    AppState s;
    s.player.gpu = &gpu;
    s.view.language = Language::English;
    REQUIRE(open_in_player(s, scene.string()));
    CHECK(s.player.bookmarks.marks.empty());
    CHECK(s.player.bookmarks.file == dir.path / "single_triangle.bookmarks.json");
    // B at a scanline: the popup offers the step's name; Return keeps it.
    seek_by_text(*s.player.player, "scanline 14");
    const std::uint64_t scan = s.player.player->step_index();
    apply_shortcut(s, Shortcut::Bookmark);
    testing::headless_frame(s);
    REQUIRE(any_popup_open());
    CHECK(std::string(s.player.bookmark_name.data()) ==
          "scanline y = 14 of triangle 0 of object 0");
    testing::headless_frame(s);  // the field takes the keyboard focus
    testing::press_return(s);
    CHECK_FALSE(any_popup_open());
    REQUIRE(s.player.bookmarks.marks.size() == 1);
    // B at a pixel, named by typing over the default (selected when the popup opens).
    seek_by_text(*s.player.player, "pixel 20,14");
    const std::uint64_t pixel = s.player.player->step_index();
    apply_shortcut(s, Shortcut::Bookmark);
    testing::headless_frame(s);
    testing::headless_frame(s);  // the field takes the keyboard focus
    ImGui::GetIO().AddInputCharactersUTF8("I_p の値");
    testing::headless_frame(s);
    testing::press_return(s);
    REQUIRE(s.player.bookmarks.marks.size() == 2);
    CHECK(s.player.bookmarks.marks[1] == Bookmark{"I_p の値", pixel, "pixel (20, 14)"});
    CHECK(s.player.bookmarks.unsaved);
    // Quitting now asks once; a second quit goes.
    s.quit = true;
    CHECK_FALSE(may_quit(s));
    CHECK_FALSE(s.quit);
    testing::headless_frame(s);
    CHECK(any_popup_open());
    s.quit = true;
    CHECK(may_quit(s));
    s.close_popups = true;
    testing::headless_frame(s);
    s.quit = false;
    // Ctrl+S: written beside the scene, the scene untouched.
    const std::string scene_before = slurp(scene);
    apply_shortcut(s, Shortcut::SaveBookmarks);
    CHECK_FALSE(s.player.bookmarks.unsaved);
    CHECK(slurp(scene) == scene_before);
    CHECK(read_bookmarks(s.player.bookmarks.file) == s.player.bookmarks.marks);
    // Saved: quitting asks nothing.
    s.quit_asked = false;
    s.quit = true;
    CHECK(may_quit(s));
    s.quit = false;
    // Opened again: read back; ] and [ go through them in order, and stop at the ends.
    s.player.bookmarks = BookmarkList{};
    REQUIRE(open_in_player(s, scene.string()));
    REQUIRE(s.player.bookmarks.marks.size() == 2);
    CHECK_FALSE(s.player.bookmarks.unsaved);
    s.player.player->seek(0);
    apply_shortcut(s, Shortcut::NextBookmark);
    CHECK(s.player.player->step_index() == scan);
    apply_shortcut(s, Shortcut::NextBookmark);
    CHECK(s.player.player->step_index() == pixel);
    apply_shortcut(s, Shortcut::NextBookmark);
    CHECK(s.player.player->step_index() == pixel);
    apply_shortcut(s, Shortcut::PreviousBookmark);
    CHECK(s.player.player->step_index() == scan);
    // Presentation mode: the same keys, and its heading names the bookmark.
    apply_shortcut(s, Shortcut::Present);
    apply_shortcut(s, Shortcut::NextBookmark);
    CHECK(s.player.player->step_index() == pixel);
    CHECK_THAT(testing::frame_text(s), Contains("\u00bb I_p の値 · "));
    CHECK(s.player.message.empty());
    // A bad bookmarks file: said in the window; marks may be made, but never saved over it.
    const std::string bad = R"({"shadelab_bookmarks": 1, "bookmarks": [{"name": "", "step": 1}]})";
    std::ofstream(s.player.bookmarks.file) << bad;
    s.view.present = false;
    REQUIRE(open_in_player(s, scene.string()));
    CHECK_THAT(s.player.message, Contains("single_triangle.bookmarks.json: /bookmarks/0/name:"));
    CHECK(s.player.bookmarks.marks.empty());
    mark_step(s.player.bookmarks, *s.player.player, "new");
    apply_shortcut(s, Shortcut::SaveBookmarks);
    CHECK(s.player.bookmarks.unsaved);
    CHECK_THAT(s.player.message, Contains("not saved over it"));
    CHECK(slurp(s.player.bookmarks.file) == bad);
    // The shortcut list names the keys.
    bool b = false, jump = false;
    for (const ShortcutInfo& k : kShortcuts) {
        b |= std::string(k.keys) == "B";
        jump |= std::string(k.keys) == "] / [";
    }
    CHECK(b);
    CHECK(jump);
}
