// The lesson panel with a progress file it cannot read or write: the lesson opens and goes
// on, and the panel keeps the reason to show (it used to refuse to open the lesson, with the
// reason on stderr only).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "shadelab/app/app.h"
#include "shadelab/error.h"

using namespace shadelab;
using namespace shadelab::app;
using Catch::Matchers::Contains;

TEST_CASE("lesson panel: an unreadable progress file keeps no lesson from opening",
          "[app][lessons][progress]") {
    const std::filesystem::path lesson =
        std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons/02_rendering_equation.json";
    const std::filesystem::path dir = std::filesystem::path(SHADELAB_BINARY_DIR) /
                                      ("test-output/lesson-progress-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    // A directory where the progress file should be.
    const std::filesystem::path progress = dir / "progress.json";
    std::filesystem::create_directories(progress);
    PlayerUi ui;
    LessonSession s;
    REQUIRE_NOTHROW(open_lesson(s, lesson, ui, progress));
    REQUIRE(s.lesson);
    CHECK_THAT(s.progress_problem, Contains("progress not read") &&
                                       Contains("is a directory, expected a progress file"));
    // The lesson goes on, step by step, and nothing is written over what could not be read.
    REQUIRE(s.lesson->steps.size() > 1);
    CHECK(next_step(s, ui));  // step 1 asks no question
    CHECK(s.step == 1);
    CHECK(std::filesystem::is_directory(progress));
    std::filesystem::remove_all(dir);
}
