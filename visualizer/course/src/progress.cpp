// The student's progress file (progress.h): a small JSON document,
//   {"shadelab_progress": 1, "lessons": {"10_gouraud_triangle": {"step": 4, "answered": [0, 1]}}}
// with, for a lesson whose random questions were posed with new numbers, "attempts": {"5": 2}
// (optional: older files have none, older builds ignore it). Written under a lock, one
// lesson's entry at a time, merged into what the file holds then (progress.h).
#include "shadelab/course/progress.h"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/json_reader.h"
#include "shadelab/formats/output_file.h"
#include "shadelab/formats/read_file.h"

namespace shadelab::course {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path progress_file() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && *xdg && fs::path(xdg).is_absolute())
        return fs::path(xdg) / "shadelab" / "lessons-progress.json";
    const char* home = std::getenv("HOME");
    if (home && *home) return fs::path(home) / ".local/share/shadelab/lessons-progress.json";
    return {};
}

std::string progress_not_kept() {
    if (!progress_file().empty()) return {};
    return "progress not kept: neither XDG_DATA_HOME (absolute) nor HOME is set, so there is no "
           "place for the progress file (answers are not saved)";
}

namespace {

constexpr std::size_t kMaxProgressJsonDepth = 8;

// The document `text` holds, nesting bounded before anything recursive reads it: the file
// needs 3 levels.
json parse_document(std::string_view text, const std::string& label) {
    return formats::json_reader::parse_json(
        text, label, {kMaxProgressJsonDepth, "kMaxProgressJsonDepth in progress.cpp"});
}

// The file's JSON document, or none when there is no file yet; `label` names it in errors.
std::optional<json> read_document(const fs::path& file, const std::string& label) {
    std::error_code ec;
    if (file.empty() || !fs::exists(file, ec)) return std::nullopt;
    // A regular file only, of bounded size: a progress file linked to /dev/zero is refused at
    // once (it used to be read without end), a directory is named as one.
    const std::string text = formats::read_whole_file(
        file, label,
        {"progress", kMaxProgressFileBytes, "kMaxProgressFileBytes in shadelab/course/progress.h"});
    return parse_document(text, label);
}

// The progress a document holds, checked key by key (keys this build does not know are
// left to the document).
Progress progress_of(const json& doc, const std::string& label) {
    Progress p;
    auto fail = [&](const std::string& pointer, const std::string& what) {
        throw InputError(ErrorCode::WrongType, label + ": " + pointer, what);
    };
    if (!doc.is_object() || !doc.contains("shadelab_progress") ||
        !doc["shadelab_progress"].is_number_integer())
        fail("/shadelab_progress", "expected \"shadelab_progress\": 1");
    if (doc["shadelab_progress"].get<std::int64_t>() > kProgressFormatVersion)
        throw InputError(ErrorCode::UnsupportedVersion, label + ": /shadelab_progress",
                         "newer than this build reads, expected at most " +
                             std::to_string(kProgressFormatVersion));
    if (!doc.contains("lessons") || !doc["lessons"].is_object())
        fail("/lessons", "expected an object of lessons");
    for (const auto& [id, l] : doc["lessons"].items()) {
        const std::string at = "/lessons/" + id;
        if (!l.is_object() || !l.contains("step") || !l["step"].is_number_unsigned() ||
            !l.contains("answered") || !l["answered"].is_array())
            fail(at, "expected {\"step\": N, \"answered\": [steps]}");
        LessonProgress& lp = p.lessons[id];
        lp.step = l["step"].get<std::size_t>();
        for (const json& s : l["answered"]) {
            if (!s.is_number_unsigned()) fail(at + "/answered", "expected step numbers");
            lp.answered.insert(s.get<std::size_t>());
        }
        if (!l.contains("attempts")) continue;
        if (!l["attempts"].is_object()) fail(at + "/attempts", "expected {\"step\": attempt, ...}");
        for (const auto& [step, attempt] : l["attempts"].items()) {
            std::size_t k = 0;
            const auto [end, err] = std::from_chars(step.data(), step.data() + step.size(), k);
            if (step.empty() || err != std::errc() || end != step.data() + step.size())
                fail(at + "/attempts/" + step, "expected a step number as the key");
            if (!attempt.is_number_unsigned())
                fail(at + "/attempts/" + step, "expected an attempt number (0, 1, 2, ...)");
            lp.attempts[k] = attempt.get<std::uint64_t>();
        }
    }
    return p;
}

// A lesson's entry written into the document's object for it, whose other keys stay.
void put_lesson(json& entry, const LessonProgress& l) {
    if (!entry.is_object()) entry = json::object();
    entry["step"] = l.step;
    entry["answered"] = json(l.answered);
    json attempts = json::object();
    for (const auto& [k, attempt] : l.attempts)
        if (attempt > 0) attempts[std::to_string(k)] = attempt;
    if (attempts.empty())
        entry.erase("attempts");
    else
        entry["attempts"] = std::move(attempts);
}

// flock(2) on a lock file, held while the object lives. The lock file is never removed
// (removing it would let two writers lock two different files).
class FileLock {
public:
    explicit FileLock(const fs::path& lock_file) {
        fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd_ < 0)
            throw InputError(
                ErrorCode::MissingFile, lock_file.string(),
                std::string("cannot open the progress file's lock: ") + std::strerror(errno));
        while (::flock(fd_, LOCK_EX) != 0) {
            if (errno == EINTR) continue;
            const int error = errno;
            ::close(fd_);
            throw InputError(ErrorCode::MissingFile, lock_file.string(),
                             std::string("cannot lock the progress file: ") + std::strerror(error));
        }
    }
    ~FileLock() { ::close(fd_); }  // closing releases the lock
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

private:
    int fd_ = -1;
};

// update_progress for several lessons at once.
Progress update_lessons(const fs::path& file, const std::vector<std::string>& ids,
                        const std::function<void(Progress&)>& change) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec)
        throw InputError(ErrorCode::MissingFile, file.parent_path().string(),
                         "cannot create the directory: " + ec.message());
    const FileLock lock(file.string() + ".lock");
    const std::string label = file.string();
    // A file its owner made read-only is not replaced (a rename would do it silently).
    struct stat st {};
    if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && (st.st_mode & S_IWUSR) == 0)
        throw InputError(ErrorCode::MissingFile, label,
                         "the progress file is read-only (its owner may not write it): not "
                         "saved, left as it is");
    json doc = read_document(file, label)
                   .value_or(json{{"shadelab_progress", kProgressFormatVersion},
                                  {"lessons", json::object()}});
    Progress p = progress_of(doc, label);
    change(p);
    for (const std::string& id : ids) {
        const auto it = p.lessons.find(id);
        if (it == p.lessons.end())
            doc["lessons"].erase(id);
        else
            put_lesson(doc["lessons"][id], it->second);
    }
    const std::string text = doc.dump(1) + "\n";
    // Never a file its own reader refuses: a lesson's entry is small (kMaxLessonIdBytes), so
    // only thousands of lessons could reach the limit, and then the file is kept as it was.
    if (text.size() > kMaxProgressFileBytes)
        throw InputError(
            ErrorCode::LimitExceeded, label,
            "the progress would grow to " + std::to_string(text.size()) +
                " bytes, more than its reader takes (" + std::to_string(kMaxProgressFileBytes) +
                ", kMaxProgressFileBytes in shadelab/course/progress.h); kept as it was");
    formats::write_output_file(file, text);
    return progress_of(doc, label);
}

}  // namespace

Progress read_progress(const fs::path& file) {
    const std::string label = file.string();
    const std::optional<json> doc = read_document(file, label);
    return doc ? progress_of(*doc, label) : Progress{};
}

Progress parse_progress(std::string_view text, const std::string& label) {
    return progress_of(parse_document(text, label), label);
}

Progress update_progress(const fs::path& file, const std::string& lesson_id,
                         const std::function<void(Progress&)>& change) {
    return update_lessons(file, {lesson_id}, change);
}

void merge_lesson(LessonProgress& on_disk, const LessonProgress& mine) {
    on_disk.answered.insert(mine.answered.begin(), mine.answered.end());
    on_disk.step = mine.step;
    on_disk.attempts = mine.attempts;
}

Progress save_progress(const fs::path& file, const Progress& progress,
                       const std::string& lesson_id) {
    return update_progress(file, lesson_id, [&](Progress& on_disk) {
        const auto mine = progress.lessons.find(lesson_id);
        if (mine != progress.lessons.end()) merge_lesson(on_disk.lessons[lesson_id], mine->second);
    });
}

void write_progress(const fs::path& file, const Progress& progress) {
    std::vector<std::string> ids;
    for (const auto& entry : progress.lessons) ids.push_back(entry.first);
    update_lessons(file, ids, [&](Progress& on_disk) {
        for (const auto& [id, mine] : progress.lessons) merge_lesson(on_disk.lessons[id], mine);
    });
}

void record(Progress& progress, const Lesson& lesson, std::size_t step, bool correct) {
    LessonProgress& lp = progress.lessons[lesson.id];
    lp.step = std::max(lp.step, step);
    if (correct) lp.answered.insert(step);
}

std::uint64_t attempt_of(const Progress& progress, const Lesson& lesson, std::size_t step) {
    const auto it = progress.lessons.find(lesson.id);
    if (it == progress.lessons.end()) return 0;
    const auto a = it->second.attempts.find(step);
    return a == it->second.attempts.end() ? 0 : a->second;
}

void record_attempt(Progress& progress, const Lesson& lesson, std::size_t step,
                    std::uint64_t attempt) {
    progress.lessons[lesson.id].attempts[step] = attempt;
}

std::string summary(const Progress& progress, const Lesson& lesson) {
    std::size_t questions = 0, right = 0;
    const auto it = progress.lessons.find(lesson.id);
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        if (!lesson.steps[k].question) continue;
        ++questions;
        if (it != progress.lessons.end() && it->second.answered.count(k)) ++right;
    }
    return std::to_string(right) + "/" + std::to_string(questions);
}

}  // namespace shadelab::course
