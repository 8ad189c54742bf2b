// A student's progress through the lessons, remembered per user: for each lesson (by its id)
// the step reached, the steps whose question was answered right, and the attempt (new
// numbers) each random question was last posed with. Kept in
// $XDG_DATA_HOME/shadelab/lessons-progress.json (default ~/.local/share/shadelab/…), written
// through a temporary file and a rename; `shadelab lesson answer` and the lesson panel
// record into it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "shadelab/course/lesson.h"

namespace shadelab::course {

inline constexpr int kProgressFormatVersion = 1;

struct LessonProgress {
    std::size_t step = 0;            // the last step reached (0-based)
    std::set<std::size_t> answered;  // steps whose question was answered right
    // Steps whose random question was posed with new numbers: the attempt (absent: 0). In the
    // file as an optional "attempts": {"5": 2}, which builds without it ignore.
    std::map<std::size_t, std::uint64_t> attempts;
};

struct Progress {
    std::map<std::string, LessonProgress> lessons;  // by Lesson::id
};

// The file: $XDG_DATA_HOME/shadelab/lessons-progress.json when XDG_DATA_HOME is set and
// absolute, else $HOME/.local/share/shadelab/lessons-progress.json; empty when neither is.
std::filesystem::path progress_file();
// A missing file is no progress yet; a malformed one throws InputError naming the file and
// the JSON pointer (never silently dropped: the student's record is theirs).
Progress read_progress(const std::filesystem::path& file);
// Creates the directory when needed; through a temporary file and a rename.
void write_progress(const std::filesystem::path& file, const Progress& progress);

// Notes that `step` of `lesson` was reached, and answered right when `correct`.
void record(Progress& progress, const Lesson& lesson, std::size_t step, bool correct);
// The attempt a step's question was last posed with (0 when none was recorded), and noting it.
std::uint64_t attempt_of(const Progress& progress, const Lesson& lesson, std::size_t step);
void record_attempt(Progress& progress, const Lesson& lesson, std::size_t step,
                    std::uint64_t attempt);
// "3/4": questions answered right out of the lesson's questions.
std::string summary(const Progress& progress, const Lesson& lesson);

}  // namespace shadelab::course
