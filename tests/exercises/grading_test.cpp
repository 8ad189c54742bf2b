// The graded exercises end to end through the grader (lessons/exercises): every reference
// solution at full marks, every untouched starter at zero with the starter's hint, typical
// wrong answers caught with the intended hint and place, and a crashing, a throwing, a looping,
// a NaN and an exiting function failing only the check they happen in. Then the two report
// formats checked against the shapes Gradescope and JUnit readers expect.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/subprocess.h"

namespace {

using namespace shadelab::exercises;

// Runs the grader; its JSON as a result (a failed run fails the test with what it said).
// Its standard error is the test's own (only the standard output is JSON).
std::string run(const std::vector<std::string>& args) {
    SubprocessOptions options;
    options.capture_stderr = false;
    const SubprocessResult r = run_subprocess(args, options);
    REQUIRE(r.started);
    INFO(r.output);
    REQUIRE(r.exited());
    REQUIRE(r.exit_code() == 0);
    return r.output;
}

ExerciseResult grade(const std::string& exercise, std::vector<std::string> how) {
    std::vector<std::string> args = {SHADELAB_GRADER, "--exercise", exercise, "--lang", "en",
                                     "--time-limit",  "120"};
    args.insert(args.end(), how.begin(), how.end());
    return exercise_result_from_json(run(args));
}

// A generous limit: the sanitizer builds run the checks several times slower.
ExerciseResult variant(const std::string& exercise, const std::string& name,
                       const std::string& time_limit = "120") {
    return grade(exercise,
                 {"--module", SHADELAB_CANDIDATES, "--variant", name, "--time-limit", time_limit});
}

std::vector<std::string> exercise_names() {
    std::vector<std::string> names;
    for (const ExerciseEntry& e : exercise_list_from_json(run({SHADELAB_GRADER, "--list"})))
        names.push_back(e.name);
    return names;
}

std::string all_output(const ExerciseResult& r) {
    std::string s;
    for (const CheckResult& c : r.checks) s += c.name + ": " + c.output + "\n";
    return s;
}

const CheckResult& check(const ExerciseResult& r, const std::string& starts_with) {
    for (const CheckResult& c : r.checks)
        if (c.name.rfind(starts_with, 0) == 0) return c;
    FAIL("no check named " << starts_with << "… in " << r.exercise);
    return r.checks.front();
}

}  // namespace

TEST_CASE("The ten exercises, each with four checks worth 10 points", "[exercises]") {
    const std::vector<std::string> names = exercise_names();
    CHECK(names == std::vector<std::string>{"ambient", "edge_I", "edge_x", "face_normal", "lambert",
                                            "phong_normal", "phong_specular", "span_I",
                                            "transparency", "vertex_normal"});
}

TEST_CASE("Every reference solution scores full marks", "[exercises]") {
    for (const std::string& name : exercise_names()) {
        const ExerciseResult r = grade(name, {"--reference"});
        INFO(name << "\n" << all_output(r));
        CHECK(r.checks.size() == 4);
        CHECK(r.max_points() == 10.0);
        CHECK(r.points() == 10.0);
        for (const CheckResult& c : r.checks) {
            CHECK(c.status == CheckStatus::Passed);
            CHECK(c.output.empty());
        }
    }
}

TEST_CASE("Every untouched starter scores zero, each check saying it is still the starter",
          "[exercises]") {
    for (const std::string& name : exercise_names()) {
        const ExerciseResult r =
            grade(name, {"--module", std::string(SHADELAB_STARTERS) + "/" + name + ".so",
                         "--starter-unchanged"});
        INFO(name << "\n" << all_output(r));
        CHECK(r.points() == 0.0);
        for (const CheckResult& c : r.checks) {
            CHECK(c.status == CheckStatus::Failed);
            CHECK(c.output.find("expected") != std::string::npos);
            CHECK(c.output.find("it is still the starter.") != std::string::npos);
        }
    }
}

TEST_CASE("Typical wrong answers lose points, each with the hint that names its slip",
          "[exercises]") {
    struct Wrong {
        const char *exercise, *variant, *hint;
    };
    const Wrong wrongs[] = {
        {"face_normal", "reversed", "Your normal points the other way"},
        {"face_normal", "unnormalised", "Your unit normal is not of length 1"},
        {"vertex_normal", "sum", "You returned the sum Σ N_i"},
        {"vertex_normal", "normalised", "You normalised N_v"},
        {"lambert", "no_clamp", "Your L_d is negative where the surface faces away"},
        {"lambert", "degrees", "You took the cosine of cos θ"},
        {"phong_specular", "glm_reflect", "Your R points the opposite way"},
        {"phong_specular", "no_theta_gate", "A highlight where the light does not reach"},
        {"phong_specular", "no_alpha_clamp", "cos α <= 0 (R points away from the viewer)"},
        {"ambient", "always_fraction", "Constant mode is ignored"},
        {"ambient", "tenth", "You wrote the slide's 1/10 into the code"},
        {"transparency", "swapped_K", "K_0 and K_1 are swapped"},
        {"transparency", "swapped_weights", "The weights are swapped: in the formula K_t weighs"},
        {"edge_x", "swapped_weights", "Your weights are swapped: w_1, the weight of vertex 1"},
        {"edge_x", "no_division", "The division is missing"},
        {"edge_I", "mirror", "Your I_a is the mirror image"},
        {"edge_I", "first_term", "Only I_1 w_1 came: the second term, I_2 (y_1 − y_p)/(y_1 − y_2)"},
        {"span_I", "swapped_weights", "Your weights are swapped: I_a's weight"},
        {"span_I", "mean", "You took the mean (I_a + I_b)/2"},
        {"phong_normal", "unnormalised", "Your N_p is not a unit vector"},
        {"phong_normal", "mirror", "Your N_p is the mirror image"},
    };
    std::set<std::string> covered;
    for (const Wrong& w : wrongs) {
        const ExerciseResult r = variant(w.exercise, w.variant);
        INFO(w.exercise << " / " << w.variant << "\n" << all_output(r));
        CHECK(r.points() < r.max_points());
        // The render check shows where, with the hint; every failing check gives the hint.
        const CheckResult& render = check(r, "inside the rasterizer");
        CHECK(render.status == CheckStatus::Failed);
        CHECK(render.output.find("The first difference is at ") != std::string::npos);
        CHECK(render.output.find(std::string("Hint: ") + w.hint) != std::string::npos);
        for (const CheckResult& c : r.checks)
            if (c.status == CheckStatus::Failed) CHECK(c.output.find(w.hint) != std::string::npos);
        covered.insert(w.exercise);
    }
    CHECK(covered.size() == 10);  // at least two wrong answers for every exercise
}

TEST_CASE("A mirrored I_a is placed at the first scanline of the one-triangle lesson",
          "[exercises]") {
    // single_triangle.json: v2 at screen y = 18 − 18 · 0.8 = 3.6 is the top; the first pixel
    // centre below it is y_p = 4.5, row 4, of mesh triangle 0. There 1 = v2, 2 = v1 (y 25.2):
    // w_1 = (4.5 − 25.2)/(3.6 − 25.2) = 0.95833, so I_a = 0.941 · 0.95833 + 0.554 · 0.04167 =
    // 0.925 (red) and the mirror gives 0.941 · 0.04167 + 0.554 · 0.95833 = 0.570.
    const ExerciseResult r = variant("edge_I", "mirror");
    const std::string& out = check(r, "inside the rasterizer").output;
    INFO(out);
    CHECK(out.find("The first difference is at scanline y = 4 of triangle 0 of object 0 (y_p = "
                   "4.5, upper half)") != std::string::npos);
    CHECK(out.find("I_a: expected (0.925") != std::string::npos);
    CHECK(out.find("got (0.569") != std::string::npos);
    CHECK(out.find("I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)") !=
          std::string::npos);  // the reference's derivation at that scanline
}

TEST_CASE(
    "Option --images writes the reference, the candidate and the differing pixels side by side",
    "[exercises]") {
    const std::string dir = std::string(SHADELAB_BINARY_DIR) + "/test-output/grade-images";
    std::remove((dir + "/edge_I-single_triangle.png").c_str());
    std::filesystem::create_directories(dir);
    const ExerciseResult r =
        grade("edge_I", {"--module", SHADELAB_CANDIDATES, "--variant", "mirror", "--images", dir});
    const std::string& out = check(r, "inside the rasterizer").output;
    INFO(out);
    CHECK(out.find("differing pixels in magenta): " + dir + "/edge_I-single_triangle.png") !=
          std::string::npos);
    // The 48 × 36 lesson scaled by ⌈240/36⌉ = 7 to 336 × 252, three panels and two 4-pixel
    // gaps: 3 · 336 + 8 = 1016 × 252. A PNG's IHDR holds the width and height at bytes 16..23.
    std::FILE* f = std::fopen((dir + "/edge_I-single_triangle.png").c_str(), "rb");
    REQUIRE(f);
    unsigned char header[24] = {};
    CHECK(std::fread(header, 1, 24, f) == 24);
    std::fclose(f);
    auto be32 = [&](int at) {
        return (unsigned(header[at]) << 24) | (unsigned(header[at + 1]) << 16) |
               (unsigned(header[at + 2]) << 8) | unsigned(header[at + 3]);
    };
    CHECK(be32(16) == 1016u);
    CHECK(be32(20) == 252u);
}

TEST_CASE("A crash, an exception, an endless loop, NaN or exit() fails only its own check",
          "[exercises][isolation]") {
    // Each variant misbehaves only at w_1 = 1 (the crossing at vertex 1), which the edge cases
    // hold: that check gets 0 with the reason, the other three their 8 points.
    struct Misbehaving {
        const char* variant;
        CheckStatus status;
        const char* reason;
    };
    const Misbehaving cases[] = {
        {"crash", CheckStatus::Crashed, "The check crashed: SIGSEGV"},
        {"throw", CheckStatus::Failed,
         "Your function threw an exception: I_a at vertex 1 is not implemented"},
        {"loop", CheckStatus::TimedOut, "ran longer than the time limit of 3 s"},
        {"nan", CheckStatus::Failed, "Your function returns NaN"},
        {"exit", CheckStatus::Error, "ended without a verdict (exit status "},
    };
    for (const Misbehaving& m : cases) {
        const ExerciseResult r = variant("edge_I", m.variant, "3");
        INFO(m.variant << "\n" << all_output(r));
        CHECK(r.points() == 8.0);
        const CheckResult& edge = check(r, "edge cases");
        CHECK(edge.status == m.status);
        CHECK(edge.points == 0.0);
        CHECK(edge.output.find(m.reason) != std::string::npos);
        if (m.status == CheckStatus::TimedOut) {
            CHECK(edge.seconds >= 3.0);
            CHECK(edge.seconds < 8.0);  // killed soon after the limit, not left running
        }
        for (const CheckResult& c : r.checks)
            if (&c != &edge) CHECK(c.status == CheckStatus::Passed);
    }
}

// [SECTION] the report formats ------------------------------------------------------------------

namespace {

// A result with every status and text that needs escaping in XML and JSON.
std::vector<ExerciseResult> sample_results() {
    std::vector<ExerciseResult> results = {variant("edge_I", "mirror"),
                                           variant("edge_I", "crash", "1")};
    results[1].exercise = "edge_I_crash";
    ExerciseResult odd;
    odd.exercise = "face_normal";
    odd.title = "odd <text> & \"quotes\"";
    odd.checks.push_back({"build", 0.0, 10.0, CheckStatus::NotBuilt,
                          "error: expected ';' before '}' <&> \x01\xff", 0.0, ""});
    odd.checks.push_back({"timed", 0.0, 2.0, CheckStatus::TimedOut, "loop", 1.5, ""});
    results.push_back(odd);
    return results;
}

// A minimal XML reader for the subset JUnit files use: elements, attributes in double quotes,
// text, the five entities, an XML declaration. Throws on anything malformed.
struct Element {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::vector<Element> children;
    std::string text;
};

struct XmlReader {
    const std::string& s;
    std::size_t i = 0;
    void fail(const std::string& why) const {
        throw std::runtime_error("XML at " + std::to_string(i) + ": " + why);
    }
    void space() {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    }
    std::string unescaped(const std::string& raw) const {
        std::string out;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '<') fail("raw < in text");
            if (raw[k] != '&') {
                out += raw[k];
                continue;
            }
            const std::size_t end = raw.find(';', k);
            if (end == std::string::npos) fail("& without ;");
            const std::string entity = raw.substr(k + 1, end - k - 1);
            const std::map<std::string, char> known = {
                {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
            if (!known.count(entity)) fail("unknown entity &" + entity + ";");
            out += known.at(entity);
            k = end;
        }
        for (char c : out)
            if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
                fail("a control character XML 1.0 forbids");
        return out;
    }
    std::string name() {
        const std::size_t start = i;
        while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
        if (i == start) fail("expected a name");
        return s.substr(start, i - start);
    }
    Element element() {
        if (s[i] != '<') fail("expected <");
        ++i;
        Element e;
        e.name = name();
        for (;;) {
            space();
            if (s.compare(i, 2, "/>") == 0) return i += 2, e;
            if (s[i] == '>') break;
            const std::string key = name();
            if (s.compare(i, 2, "=\"") != 0) fail("expected =\"");
            i += 2;
            const std::size_t end = s.find('"', i);
            if (end == std::string::npos) fail("unterminated attribute");
            if (e.attributes.count(key)) fail("attribute twice: " + key);
            e.attributes[key] = unescaped(s.substr(i, end - i));
            i = end + 1;
        }
        ++i;
        for (;;) {
            const std::size_t lt = s.find('<', i);
            if (lt == std::string::npos) fail("unterminated element " + e.name);
            e.text += unescaped(s.substr(i, lt - i));
            i = lt;
            if (s.compare(i, 2, "</") == 0) {
                i += 2;
                if (name() != e.name) fail("mismatched end of " + e.name);
                if (s[i] != '>') fail("expected >");
                return ++i, e;
            }
            e.children.push_back(element());
        }
    }
    Element document() {
        if (s.compare(0, 5, "<?xml") != 0) fail("no XML declaration");
        i = s.find("?>") + 2;
        space();
        Element root = element();
        space();
        if (i != s.size()) fail("text after the root element");
        return root;
    }
};

bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0';
}

}  // namespace

TEST_CASE("Format gradescope: results.json has Gradescope's documented shape", "[exercises]") {
    const std::vector<ExerciseResult> results = sample_results();
    const nlohmann::json j = nlohmann::json::parse(to_gradescope_json(results));  // valid JSON
    // Top level: "score" (number), "tests" (array); optional "output" (string),
    // "stdout_visibility" (one of the visibilities).
    const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published",
                                                "visible"};
    REQUIRE(j.is_object());
    REQUIRE(j.contains("score"));
    CHECK(j["score"].is_number());
    CHECK(j["output"].is_string());
    CHECK(visibilities.count(j["stdout_visibility"].get<std::string>()) == 1);
    REQUIRE(j["tests"].is_array());
    std::size_t checks = 0;
    double score = 0.0;
    for (const ExerciseResult& r : results) checks += r.checks.size();
    REQUIRE(j["tests"].size() == checks);
    for (const nlohmann::json& t : j["tests"]) {
        INFO(t.dump());
        REQUIRE(t.is_object());
        CHECK(t["name"].is_string());
        CHECK(t["score"].is_number());
        CHECK(t["max_score"].is_number());
        CHECK(t["output"].is_string());
        CHECK(visibilities.count(t["visibility"].get<std::string>()) == 1);
        CHECK(t["score"].get<double>() <= t["max_score"].get<double>());
        score += t["score"].get<double>();
        for (auto it = t.begin(); it != t.end(); ++it)  // no key Gradescope does not define
            CHECK(std::set<std::string>{"name", "score", "max_score", "output", "visibility"}.count(
                      it.key()) == 1);
    }
    CHECK(j["score"].get<double>() == score);
    // mirror: 0 of 10; crash: 8 of 10 (edge cases crashed); the odd one 0 of 12.
    CHECK(score == 8.0);
    CHECK(j["tests"][0]["name"] == "edge_I: hand-worked cases");
    CHECK(j["tests"][0]["output"].get<std::string>().rfind("failed\nI_a: 2 of 2 cases", 0) == 0);
}

TEST_CASE("Format junit: the XML has the usual JUnit elements and attributes", "[exercises]") {
    const std::vector<ExerciseResult> results = sample_results();
    const std::string xml = to_junit_xml(results);
    XmlReader reader{xml};
    const Element root = reader.document();
    CHECK(root.name == "testsuites");
    for (const char* a : {"name", "tests", "failures", "errors", "time"})
        CHECK(root.attributes.count(a) == 1);
    REQUIRE(root.children.size() == results.size());
    std::size_t tests = 0, failures = 0, errors = 0;
    for (std::size_t k = 0; k < results.size(); ++k) {
        const Element& suite = root.children[k];
        INFO("testsuite " << k);
        CHECK(suite.name == "testsuite");
        for (const char* a : {"name", "tests", "failures", "errors", "skipped", "time"})
            REQUIRE(suite.attributes.count(a) == 1);
        CHECK(is_number(suite.attributes.at("time")));
        CHECK(suite.attributes.at("name") == "shadelab." + results[k].exercise);
        std::size_t f = 0, e = 0;
        for (const Element& tc : suite.children) {
            CHECK(tc.name == "testcase");
            for (const char* a : {"name", "classname", "time"})
                REQUIRE(tc.attributes.count(a) == 1);
            CHECK(is_number(tc.attributes.at("time")));
            CHECK(tc.children.size() <= 1);
            for (const Element& verdict : tc.children) {
                CHECK((verdict.name == "failure" || verdict.name == "error"));
                CHECK(verdict.attributes.count("message") == 1);
                CHECK(verdict.attributes.count("type") == 1);
                CHECK(!verdict.text.empty());
                (verdict.name == "failure" ? f : e) += 1;
            }
        }
        CHECK(suite.attributes.at("tests") == std::to_string(suite.children.size()));
        CHECK(suite.attributes.at("failures") == std::to_string(f));
        CHECK(suite.attributes.at("errors") == std::to_string(e));
        tests += suite.children.size(), failures += f, errors += e;
    }
    CHECK(root.attributes.at("tests") == std::to_string(tests));
    CHECK(root.attributes.at("failures") == std::to_string(failures));
    CHECK(root.attributes.at("errors") == std::to_string(errors));
    // mirror: 4 failures; crash: 1 error (the crash); odd: 2 errors (not built, timed out).
    CHECK(failures == 4);
    CHECK(errors == 3);
    // The escaped text reads back as it was, less the control character XML forbids.
    const Element& odd = root.children[2].children[0].children[0];
    CHECK(odd.text.find("error: expected ';' before '}' <&> ") == 0);
}

TEST_CASE("The grader's JSON reads back, and a broken one is refused naming the field",
          "[exercises]") {
    const ExerciseResult r = variant("edge_I", "mirror");
    const ExerciseResult back = exercise_result_from_json(to_json(r));
    REQUIRE(back.checks.size() == r.checks.size());
    CHECK(back.checks[3].output == r.checks[3].output);
    CHECK(back.points() == r.points());
    CHECK_THROWS_WITH(exercise_result_from_json("{\"exercise\": \"x\", \"title\": \"t\", "
                                                "\"checks\": [{\"name\": 3}]}"),
                      "/checks/0/name: expected a string");
    CHECK_THROWS_WITH(exercise_result_from_json("not json"), "the grader's output is not JSON");
}
