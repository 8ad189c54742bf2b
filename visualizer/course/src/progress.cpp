// The student's progress file (progress.h): a small JSON document,
//   {"shadelab_progress": 1, "lessons": {"10_gouraud_triangle": {"step": 4, "answered": [0, 1]}}}
// with, for a lesson whose random questions were posed with new numbers, "attempts": {"5": 2}
// (optional: older files have none, older builds ignore it).
#include "shadelab/course/progress.h"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/output_file.h"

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

Progress read_progress(const fs::path& file) {
    Progress p;
    std::error_code ec;
    if (file.empty() || !fs::exists(file, ec)) return p;
    const std::string label = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, label, "cannot read the progress file");
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str().size() > (1u << 20))
        throw InputError(ErrorCode::LimitExceeded, label, "progress file larger than 1 MiB");
    json doc;
    try {
        doc = json::parse(text.str());
    } catch (const json::exception& e) {
        throw InputError(ErrorCode::ParseError, label, std::string("not JSON: ") + e.what());
    }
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

void write_progress(const fs::path& file, const Progress& progress) {
    json doc = {{"shadelab_progress", kProgressFormatVersion}, {"lessons", json::object()}};
    for (const auto& [id, l] : progress.lessons) {
        doc["lessons"][id] = {{"step", l.step}, {"answered", json(l.answered)}};
        json attempts = json::object();
        for (const auto& [k, attempt] : l.attempts)
            if (attempt > 0) attempts[std::to_string(k)] = attempt;
        if (!attempts.empty()) doc["lessons"][id]["attempts"] = std::move(attempts);
    }
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec)
        throw InputError(ErrorCode::MissingFile, file.parent_path().string(),
                         "cannot create the directory: " + ec.message());
    formats::write_output_file(file, doc.dump(1) + "\n");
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
