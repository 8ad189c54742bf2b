// A student's progress through the lessons, remembered per user: for each lesson (by its id)
// the step reached, the steps whose question was answered right, and the attempt (new
// numbers) each random question was last posed with. Kept in
// $XDG_DATA_HOME/shadelab/lessons-progress.json (default ~/.local/share/shadelab/…).
// `shadelab lesson answer` and the lesson panel both record into it, at the same time if
// need be: every writer re-reads the file under a lock and writes back only its own lesson's
// entry, merged, through a temporary file and a rename.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>

#include "shadelab/course/lesson.h"

namespace shadelab::course {

inline constexpr int kProgressFormatVersion = 1;
// The largest progress file read, and written: a writer never leaves a file its reader would
// refuse. One lesson's entry takes at most a few kilobytes (kMaxLessonIdBytes, kMaxLessonSteps).
inline constexpr std::uintmax_t kMaxProgressFileBytes = std::uintmax_t(4) << 20;  // 4 MiB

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
// Why progress_file() is empty, as the command line and the lesson panel say it ("progress not
// kept: neither XDG_DATA_HOME (absolute) nor HOME is set"); empty when there is a file.
std::string progress_not_kept();
// A missing file is no progress yet; a malformed one throws InputError naming the file and
// the JSON pointer (never silently dropped: the student's record is theirs).
Progress read_progress(const std::filesystem::path& file);
// What read_progress does once the file is read: the document `text` checked key by key, with
// `label` naming it in errors (what the fuzz target tests/fuzz/fuzz_progress.cpp calls).
Progress parse_progress(std::string_view text, const std::string& label);

// The one way the file is written. Under the lock (flock(2) on `file` + ".lock", beside it;
// the directory is made when needed): reads the file, lets `change` alter the entry of
// lesson `lesson_id` in what was read, and writes that entry back through a temporary file
// and a rename. Every other lesson's entry, and every key this build does not know (an older
// or a newer build's), stays as it is on disk. Returns the progress the file now holds.
// Throws InputError as read_progress does (a malformed file is left as it is), or naming the
// file when it cannot be locked or written.
Progress update_progress(const std::filesystem::path& file, const std::string& lesson_id,
                         const std::function<void(Progress&)>& change);
// How a writer's copy of a lesson's entry (one read a while ago, as the lesson panel holds it)
// joins the entry on disk: the steps answered right in either; the writer's step and attempts.
void merge_lesson(LessonProgress& on_disk, const LessonProgress& mine);
// Saves `progress`'s entry for `lesson_id` as update_progress does, merged by merge_lesson;
// returns the progress the file now holds (the other lessons as other writers left them).
Progress save_progress(const std::filesystem::path& file, const Progress& progress,
                       const std::string& lesson_id);
// Every lesson of `progress` saved as save_progress saves one (a lesson the file has and
// `progress` has not is kept).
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
