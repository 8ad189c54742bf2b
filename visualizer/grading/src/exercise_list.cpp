// The grader's list of exercises, written and read as JSON lines (exercise_list.h).
#include "shadelab/grading/exercise_list.h"

#include <sstream>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/grading/subprocess.h"

namespace shadelab::exercises {

std::string to_json(const ExerciseEntry& entry) {
    nlohmann::ordered_json j;
    j["name"] = entry.name;
    j["starter"] = entry.starter;
    j["title_en"] = entry.title_en;
    j["title_ja"] = entry.title_ja;
    j["points"] = entry.points;
    j["checks"] = nlohmann::ordered_json::array();
    for (const CheckEntry& c : entry.checks)
        j["checks"].push_back({{"id", c.id}, {"points", c.points}});
    j["functions"] = entry.functions;
    return j.dump();
}

std::vector<ExerciseEntry> exercise_list_from_json(const std::string& text) {
    std::vector<ExerciseEntry> list;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
        if (!j.is_object() || !j.contains("name") || !j["name"].is_string()) continue;
        const auto text_of = [&](const char* key) {
            return j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                         : std::string();
        };
        ExerciseEntry e{text_of("name"),
                        text_of("starter"),
                        text_of("title_en"),
                        text_of("title_ja"),
                        0.0,
                        {},
                        {}};
        if (j.contains("points") && j["points"].is_number()) e.points = j["points"].get<double>();
        if (j.contains("checks") && j["checks"].is_array())
            for (const nlohmann::json& c : j["checks"])
                if (c.is_object() && c.contains("id") && c["id"].is_string() &&
                    c.contains("points") && c["points"].is_number())
                    e.checks.push_back({c["id"].get<std::string>(), c["points"].get<double>()});
        if (j.contains("functions") && j["functions"].is_array())
            for (const nlohmann::json& f : j["functions"])
                if (f.is_string()) e.functions.push_back(f.get<std::string>());
        if (!e.name.empty()) list.push_back(e);
    }
    return list;
}

const char* grader_path() {
    return SHADELAB_GRADER;
}

std::vector<ExerciseEntry> list_exercises() {
    const SubprocessResult run = run_subprocess({grader_path(), "--list"});
    if (run.shell_status() != 0)
        throw InputError(ErrorCode::MissingFile, grader_path(),
                         "the grader did not run (build it: cmake --build build/default --target "
                         "shadelab_grader): " +
                             run.output);
    return exercise_list_from_json(run.output);
}

const ExerciseEntry& find_entry(const std::vector<ExerciseEntry>& list, const std::string& name,
                                Language lang) {
    for (const ExerciseEntry& e : list)
        if (e.name == name) return e;
    std::string names;
    for (const ExerciseEntry& e : list) names += (names.empty() ? "" : ", ") + e.name;
    throw InputError(
        ErrorCode::BadArgument, name,
        pick(lang, "no such exercise; the exercises are: ", "そのような演習はない。演習: ") +
            names);
}

}  // namespace shadelab::exercises
