// The lesson panel with a progress file it cannot read or write: the lesson opens and goes
// on, and the panel keeps the reason to show (it used to refuse to open the lesson, with the
// reason on stderr only); with HOME unset it says that progress is not kept, as the command
// line does.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <unistd.h>

#include "shadelab/app/app.h"
#include "shadelab/course/progress.h"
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

namespace {

// An environment variable unset while the object lives, then put back as it was.
class Unset {
public:
    explicit Unset(const char* name) : name_(name) {
        if (const char* v = std::getenv(name)) old_ = v;
        ::unsetenv(name);
    }
    ~Unset() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
    }
    Unset(const Unset&) = delete;
    Unset& operator=(const Unset&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("lesson panel: with HOME unset, the panel says that progress is not kept",
          "[app][lessons][progress]") {
    const std::filesystem::path lessons =
        std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons";
    const Unset home("HOME"), xdg("XDG_DATA_HOME");
    REQUIRE(course::progress_file().empty());
    PlayerUi ui;
    LessonSession s;
    REQUIRE_NOTHROW(open_student_lesson(s, lessons / "02_rendering_equation.json", ui));
    REQUIRE(s.lesson);
    // The command line's words ("shadelab: progress not kept: ..."), in the panel.
    CHECK(s.progress_problem == course::progress_not_kept());
    CHECK_THAT(s.progress_problem, Contains("progress not kept") && Contains("HOME is set") &&
                                       Contains("answers are not saved"));
    CHECK(s.progress_path.empty());
    // The next lesson of the course keeps saying it.
    switch_lesson(s, lessons / "04_lambert.json", ui);
    CHECK(s.lesson->id == "04_lambert");
    CHECK(s.progress_problem == course::progress_not_kept());
}

TEST_CASE("lesson panel: with a progress file, open_student_lesson says nothing of it",
          "[app][lessons][progress]") {
    const std::filesystem::path dir = std::filesystem::path(SHADELAB_BINARY_DIR) /
                                      ("test-output/lesson-home-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const Unset xdg("XDG_DATA_HOME");
    const std::optional<std::string> old_home =
        std::getenv("HOME") ? std::optional<std::string>(std::getenv("HOME")) : std::nullopt;
    ::setenv("HOME", dir.c_str(), 1);
    PlayerUi ui;
    LessonSession s;
    open_student_lesson(
        s,
        std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons/lessons/02_rendering_equation.json",
        ui);
    CHECK(s.progress_problem.empty());
    CHECK(s.progress_path == dir / ".local/share/shadelab/lessons-progress.json");
    if (old_home)
        ::setenv("HOME", old_home->c_str(), 1);
    else
        ::unsetenv("HOME");
    std::filesystem::remove_all(dir);
}
