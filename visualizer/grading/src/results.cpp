// Grading results as JSON (the grader's output), Gradescope's results.json, JUnit XML and a
// score table (results.h).
#include "shadelab/grading/results.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace shadelab::exercises {

namespace {

using nlohmann::json;

const char* const kStatusNames[] = {"passed",    "failed", "crashed",
                                    "timed out", "error",  "not built"};

// A value of `j` by key, of the wanted type, or a message naming what is wrong.
template <class T>
T field(const json& j, const char* key, const std::string& where) {
    if (!j.is_object() || !j.contains(key))
        throw std::runtime_error(where + ": missing \"" + key + "\"");
    const json& v = j.at(key);
    if constexpr (std::is_same_v<T, std::string>) {
        if (!v.is_string()) throw std::runtime_error(where + "/" + key + ": expected a string");
    } else {
        if (!v.is_number()) throw std::runtime_error(where + "/" + key + ": expected a number");
    }
    return v.get<T>();
}

std::string seconds_text(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", s);
    return buffer;
}

std::string points_text(double p) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", p);
    return buffer;
}

// Text as XML character data or an attribute value: the five special characters escaped,
// and the characters XML 1.0 forbids (control characters but tab, newline, return) dropped.
std::string xml_escaped(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') continue;
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

// JSON text must be valid UTF-8: a student's output may print any bytes, so bytes that do not
// form UTF-8 become U+FFFD.
std::string valid_utf8(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const int len = c < 0x80         ? 1
                        : (c >> 5) == 6  ? 2
                        : (c >> 4) == 14 ? 3
                        : (c >> 3) == 30 ? 4
                                         : 0;
        bool ok = len > 0 && i + std::size_t(len) <= s.size();
        for (int k = 1; ok && k < len; ++k)
            ok = (static_cast<unsigned char>(s[i + std::size_t(k)]) >> 6) == 2;
        if (ok) {
            out.append(s, i, std::size_t(len));
            i += std::size_t(len);
        } else {
            out += "\xEF\xBF\xBD";
            ++i;
        }
    }
    return out;
}

}  // namespace

const char* to_string(CheckStatus s) {
    return kStatusNames[static_cast<int>(s)];
}

CheckStatus check_status_from(const std::string& name) {
    for (int i = 0; i < 6; ++i)
        if (name == kStatusNames[i]) return static_cast<CheckStatus>(i);
    return CheckStatus::Error;
}

double ExerciseResult::points() const {
    double p = 0.0;
    for (const CheckResult& c : checks) p += c.points;
    return p;
}

double ExerciseResult::max_points() const {
    double p = 0.0;
    for (const CheckResult& c : checks) p += c.max_points;
    return p;
}

std::string to_json(const ExerciseResult& r) {
    json checks = json::array();
    for (const CheckResult& c : r.checks) {
        checks.push_back({{"name", valid_utf8(c.name)},
                          {"points", c.points},
                          {"max_points", c.max_points},
                          {"status", to_string(c.status)},
                          {"output", valid_utf8(c.output)},
                          {"seconds", c.seconds},
                          {"id", valid_utf8(c.id)}});
    }
    const json j = {{"exercise", r.exercise},
                    {"title", valid_utf8(r.title)},
                    {"checks", checks},
                    {"sandbox", valid_utf8(r.sandbox)}};
    return j.dump(2) + "\n";
}

ExerciseResult exercise_result_from_json(const std::string& text) {
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) throw std::runtime_error("the grader's output is not JSON");
    ExerciseResult r;
    r.exercise = field<std::string>(j, "exercise", "");
    r.title = field<std::string>(j, "title", "");
    if (!j.contains("checks") || !j.at("checks").is_array())
        throw std::runtime_error("/checks: expected an array");
    int k = 0;
    for (const json& c : j.at("checks")) {
        const std::string where = "/checks/" + std::to_string(k++);
        CheckResult check;
        check.name = field<std::string>(c, "name", where);
        check.points = field<double>(c, "points", where);
        check.max_points = field<double>(c, "max_points", where);
        check.status = check_status_from(field<std::string>(c, "status", where));
        check.output = field<std::string>(c, "output", where);
        check.seconds = field<double>(c, "seconds", where);
        if (c.contains("id")) check.id = field<std::string>(c, "id", where);
        r.checks.push_back(std::move(check));
    }
    if (j.contains("sandbox")) r.sandbox = field<std::string>(j, "sandbox", "");
    return r;
}

namespace {

// The sandboxes the results were graded in, one line each ("heading: notes"); none said: "".
std::string sandbox_text(const std::vector<ExerciseResult>& results, const std::string& heading) {
    std::vector<std::string> seen;
    for (const ExerciseResult& r : results)
        if (!r.sandbox.empty() && std::find(seen.begin(), seen.end(), r.sandbox) == seen.end())
            seen.push_back(r.sandbox);
    std::string out;
    for (const std::string& s : seen) out += heading + ": " + s + "\n";
    return out;
}

}  // namespace

std::string to_gradescope_json(const std::vector<ExerciseResult>& results) {
    json tests = json::array();
    double score = 0.0, max_score = 0.0;
    for (const ExerciseResult& r : results) {
        for (const CheckResult& c : r.checks) {
            std::string output = std::string(to_string(c.status));
            if (!c.output.empty()) output += "\n" + c.output;
            tests.push_back({{"name", valid_utf8(r.exercise + ": " + c.name)},
                             {"score", c.points},
                             {"max_score", c.max_points},
                             {"output", valid_utf8(output)},
                             {"visibility", "visible"}});
            score += c.points;
            max_score += c.max_points;
        }
    }
    const json j = {
        {"score", score},
        {"output", valid_utf8("ShadeLab: " + points_text(score) + " / " + points_text(max_score) +
                              "\n" + sandbox_text(results, "Sandbox"))},
        {"stdout_visibility", "visible"},
        {"tests", tests}};
    return j.dump(2) + "\n";
}

std::string to_classroom_json(const std::vector<ExerciseResult>& results) {
    json tests = json::array();
    double max_score = 0.0;
    bool all_passed = true;
    for (const ExerciseResult& r : results) {
        for (const CheckResult& c : r.checks) {
            const bool passed = c.status == CheckStatus::Passed;
            all_passed = all_passed && passed;
            std::string message = std::string(to_string(c.status));
            if (!c.output.empty()) message += "\n" + c.output;
            tests.push_back({{"name", valid_utf8(r.exercise + ": " + c.name)},
                             {"status", passed ? "pass" : "fail"},
                             {"score", c.points},
                             {"message", valid_utf8(message)},
                             {"line_no", 0},
                             {"execution_time", seconds_text(c.seconds) + "s"}});
            max_score += c.max_points;
        }
    }
    const json j = {{"version", 1},
                    {"status", all_passed ? "pass" : "fail"},
                    {"max_score", max_score},
                    {"tests", tests}};
    return j.dump(2) + "\n";
}

std::string to_junit_xml(const std::vector<ExerciseResult>& results) {
    std::size_t tests = 0, failures = 0, errors = 0;
    double time = 0.0;
    std::string suites;
    for (const ExerciseResult& r : results) {
        std::size_t t = 0, f = 0, e = 0;
        double s = 0.0;
        std::string cases;
        for (const CheckResult& c : r.checks) {
            ++t;
            s += c.seconds;
            cases += "    <testcase name=\"" + xml_escaped(c.name) + "\" classname=\"" +
                     xml_escaped("shadelab." + r.exercise) + "\" time=\"" +
                     seconds_text(c.seconds) + "\">\n";
            // A wrong answer is a failure; a crash, a time-out or no build is an error.
            const bool failure = c.status == CheckStatus::Failed;
            if (c.status != CheckStatus::Passed) {
                (failure ? f : e) += 1;
                const char* tag = failure ? "failure" : "error";
                const std::string first_line = c.output.substr(0, c.output.find('\n'));
                cases += std::string("      <") + tag + " message=\"" + xml_escaped(first_line) +
                         "\" type=\"" + xml_escaped(to_string(c.status)) + "\">" +
                         xml_escaped(c.output) + "</" + tag + ">\n";
            }
            cases += "    </testcase>\n";
        }
        suites += "  <testsuite name=\"" + xml_escaped("shadelab." + r.exercise) + "\" tests=\"" +
                  std::to_string(t) + "\" failures=\"" + std::to_string(f) + "\" errors=\"" +
                  std::to_string(e) + "\" skipped=\"0\" time=\"" + seconds_text(s) + "\">\n" +
                  cases + "  </testsuite>\n";
        tests += t, failures += f, errors += e, time += s;
    }
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"shadelab grade\" "
           "tests=\"" +
           std::to_string(tests) + "\" failures=\"" + std::to_string(failures) + "\" errors=\"" +
           std::to_string(errors) + "\" time=\"" + seconds_text(time) + "\">\n" + suites +
           "</testsuites>\n";
}

std::string to_text(const std::vector<ExerciseResult>& results, bool ja, bool en) {
    auto say = [&](const std::string& e, const std::string& j) {
        return ja && en ? j + " (" + e + ")" : ja ? j : e;
    };
    std::string out;
    double score = 0.0, max_score = 0.0;
    for (const ExerciseResult& r : results) {
        out += r.exercise + " — " + r.title + ": " + points_text(r.points()) + " / " +
               points_text(r.max_points()) + "\n";
        for (const CheckResult& c : r.checks) {
            char line[64];
            std::snprintf(line, sizeof line, "  %5s / %-3s ", points_text(c.points).c_str(),
                          points_text(c.max_points).c_str());
            out += line + c.name + "  [" + to_string(c.status) + ", " + seconds_text(c.seconds) +
                   " s]\n";
        }
        score += r.points(), max_score += r.max_points();
    }
    bool any_feedback = false;
    for (const ExerciseResult& r : results) {
        for (const CheckResult& c : r.checks) {
            if (c.status == CheckStatus::Passed || c.output.empty()) continue;
            if (!any_feedback) out += "\n" + say("Feedback", "フィードバック") + ":\n";
            any_feedback = true;
            out += "\n" + r.exercise + ": " + c.name + " (" + to_string(c.status) + ")\n";
            std::size_t start = 0;
            while (start < c.output.size()) {
                const std::size_t end = c.output.find('\n', start);
                out += "  " + c.output.substr(start, end - start) + "\n";
                if (end == std::string::npos) break;
                start = end + 1;
            }
        }
    }
    out += "\n" + say("Total", "合計") + ": " + points_text(score) + " / " +
           points_text(max_score) + "\n";
    out += sandbox_text(results, say("Your code ran in a sandbox", "コードはサンドボックスで実行"));
    return out;
}

}  // namespace shadelab::exercises
