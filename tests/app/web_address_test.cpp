// The page's address (web_address.h): a link read into what to open, and what is shown
// written back as a link that opens it again.
#include <catch2/catch.hpp>

#include <filesystem>

#include "shadelab/app/app.h"
#include "shadelab/app/web_address.h"

using namespace shadelab;
using namespace shadelab::app;

namespace {
const std::filesystem::path kSource = SHADELAB_SOURCE_DIR;
const std::vector<std::string> kLessons = {"01_what_is_shading.json", "07_transparency.json",
                                           "10_gouraud_triangle.json", "extra.json"};
}  // namespace

TEST_CASE("A query names a lesson step, a scene and its step, the language, the tab",
          "[app][web]") {
    const WebAddress a = parse_address("?lesson=10&step=5&lang=ja");
    CHECK(a.lesson == "10");
    CHECK(a.step == 5);
    CHECK(a.language == Language::Japanese);
    CHECK(a.scene.empty());
    CHECK_FALSE(a.explorer);

    // "%20" and "+" are spaces, "%2C" a comma: the issue's own example.
    const WebAddress b = parse_address("scene=single_triangle&seek=pixel%2020%2C14&lang=ja%2Ben");
    CHECK(b.scene == "single_triangle");
    CHECK(b.seek == "pixel 20,14");
    CHECK(b.language == Language::JapaneseEnglish);
    CHECK(parse_address("?seek=pixel+20,14").seek == "pixel 20,14");
    CHECK(parse_address("?tab=explorer&unknown=1").explorer);
    CHECK(parse_address("").lesson.empty());
}

TEST_CASE("A value not of its kind is reported and left out", "[app][web]") {
    std::vector<std::string> problems;
    const WebAddress a = parse_address("?step=x&lang=fr&step=0&tab=figures&bench=-3", &problems);
    CHECK(a.step == 0);
    CHECK_FALSE(a.language);
    CHECK_FALSE(a.explorer);
    CHECK(a.bench == 0);
    REQUIRE(problems.size() == 5);
    CHECK(problems[0] == "step: x is not a step number (1, 2, ...)");
    CHECK(problems[1] == "lang: fr is not a language (en, ja, ja+en)");
    CHECK(problems[2] == "step: 0 is not a step number (1, 2, ...)");
    CHECK(problems[3] == "tab: figures is not a tab (player, explorer)");
    CHECK(problems[4] == "bench: -3 is not a number of frames");
    CHECK(percent_decode("100%") == "100%");  // a malformed escape stays
    CHECK(percent_decode("%4") == "%4");
}

TEST_CASE("An address written as a query reads back as itself", "[app][web]") {
    WebAddress a;
    a.scene = "single_triangle";
    a.seek = "scanline 14 of triangle 0 of object 0";
    a.language = Language::JapaneseEnglish;
    const std::string q = to_query(a);
    CHECK(q ==
          "?scene=single_triangle&seek=scanline%2014%20of%20triangle%200%20of%20object%200"
          "&lang=ja%2Ben");
    CHECK(parse_address(q) == a);
    CHECK(to_query(WebAddress{}).empty());
    WebAddress l;
    l.lesson = "10";
    l.step = 5;
    l.language = Language::Japanese;
    CHECK(to_query(l) == "?lesson=10&step=5&lang=ja");
}

TEST_CASE("A lesson key names its file by stem or by number", "[app][web]") {
    CHECK(lesson_file_for(kLessons, "10") == "10_gouraud_triangle.json");
    CHECK(lesson_file_for(kLessons, "7") == "07_transparency.json");
    CHECK(lesson_file_for(kLessons, "07") == "07_transparency.json");
    CHECK(lesson_file_for(kLessons, "10_gouraud_triangle") == "10_gouraud_triangle.json");
    CHECK(lesson_file_for(kLessons, "extra") == "extra.json");
    CHECK_FALSE(lesson_file_for(kLessons, "11"));
    CHECK_FALSE(lesson_file_for(kLessons, ""));
    CHECK(lesson_key("/lessons/lessons/10_gouraud_triangle.json") == "10");
    CHECK(lesson_key("extra.json") == "extra");
}

TEST_CASE("What is shown becomes its address: a lesson step, a scene's pixel, the explorer",
          "[app][web]") {
    AppState s;
    s.view.language = Language::English;
    CHECK(to_query(address_of(s)) == "?tab=explorer&lang=en");

    // The one-triangle scene at pixel (20, 14): the step is named, and the name seeks back.
    REQUIRE(open_in_player(s, (kSource / "lessons/scenes/single_triangle.json").string()));
    seek_by_text(*s.player.player, "pixel 20,14");
    const WebAddress a = address_of(s);
    CHECK(a.scene == "single_triangle");
    CHECK(a.seek == "pixel 20,14");
    const std::uint64_t k = s.player.player->step_index();
    s.player.player->seek(0);
    seek_by_text(*s.player.player, a.seek);
    CHECK(s.player.player->step_index() == k);

    // Lesson 10 at its third step (0-based 2): "lesson=10&step=3".
    open_lesson(s.lesson, kSource / "lessons/lessons/10_gouraud_triangle.json", s.player, {});
    s.lesson.reached = 2;
    go_to_step(s.lesson, 2, s.player);
    CHECK(to_query(address_of(s)) == "?lesson=10&step=3&lang=en");
}
