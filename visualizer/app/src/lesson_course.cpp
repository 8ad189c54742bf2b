// The course in the lesson window (lesson_panel.h): the lessons beside the open one, for
// the picker and its progress per lesson, and the next lesson at the end of one.
#include <algorithm>

#include "shadelab/app/lesson_panel.h"
#include "shadelab/error.h"

namespace shadelab::app {

void load_course(LessonSession& s) {
    s.course.clear();
    s.course_read = true;
    if (!s.lesson) return;
    const std::filesystem::path dir = std::filesystem::path(s.lesson->file).parent_path();
    for (const std::filesystem::path& f : course::list_lessons(dir.empty() ? "." : dir)) {
        try {
            s.course.push_back({f, course::load_lesson(f, false)});
        } catch (const InputError&) {
            // A lesson that does not read is not offered; `shadelab lesson check` names it.
        }
    }
}

namespace {
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec);
}
}  // namespace

std::optional<std::filesystem::path> next_lesson(const LessonSession& s) {
    if (!s.lesson) return std::nullopt;
    for (std::size_t i = 0; i + 1 < s.course.size(); ++i)
        if (same_file(s.course[i].file, s.lesson->file)) return s.course[i + 1].file;
    return std::nullopt;
}

void switch_lesson(LessonSession& s, const std::filesystem::path& file, PlayerUi& player) {
    std::vector<CourseEntry> kept = std::move(s.course);
    const bool read = s.course_read;
    // A progress file that is not kept (no HOME) or could not be read is not written for the
    // next lesson either: the reason stays in the panel.
    const std::string unsaved = s.progress_path.empty() ? s.progress_problem : std::string();
    try {
        open_lesson(s, file, player, s.progress_path);
    } catch (...) {
        s.course = std::move(kept);
        throw;
    }
    s.course = std::move(kept);
    s.course_read = read;
    if (s.progress_problem.empty()) s.progress_problem = unsaved;
}

}  // namespace shadelab::app
