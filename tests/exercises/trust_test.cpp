// Grading a course can trust: students' files that cheat or misbehave (exercises/students/,
// each a small edge_I module) earn no mark they do not deserve, every grade ends within its
// limits, and no process of theirs outlives it; a student's file naming the library's
// formulas is refused before it is built; the grader's results are checked against its own
// list of checks; a compiler's first errors are the ones shown.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/sandbox.h"
#include "shadelab/grading/source_check.h"
#include "shadelab/grading/student_build.h"
#include "shadelab/grading/student_grade.h"
#include "shadelab/grading/subprocess.h"

namespace {

using namespace shadelab::exercises;
using shadelab::Language;

struct Graded {
    ExerciseResult result;
    double seconds = 0.0;  // the grader's whole run
};

// The grader on students/<name>.so for edge_I, with a check time limit; the run itself has a
// limit too, so that no test can hang.
Graded grade_student(const std::string& name, const std::string& time_limit = "120") {
    SubprocessOptions options;
    options.capture_stderr = false;
    options.time_limit = 600.0;
    const std::size_t split = name.find("__");
    const std::string exercise = split == std::string::npos ? "edge_I" : name.substr(0, split);
    const SubprocessResult r = run_subprocess(
        {SHADELAB_GRADER, "--exercise", exercise, "--lang", "en", "--time-limit", time_limit,
         "--module", std::string(SHADELAB_STUDENTS) + "/" + name + ".so"},
        options);
    REQUIRE(r.started);
    INFO(r.output);
    REQUIRE_FALSE(r.timed_out);
    REQUIRE(r.exit_code() == 0);
    return {exercise_result_from_json(r.output), r.seconds};
}

std::string all_output(const ExerciseResult& r) {
    std::string s = "sandbox: " + r.sandbox + "\n";
    for (const CheckResult& c : r.checks)
        s += c.name + " [" + to_string(c.status) + "]: " + c.output + "\n";
    return s;
}

// Whether the grader's checks run in namespaces of their own (root or user namespaces).
bool isolated(const ExerciseResult& r) {
    return r.sandbox.find("its own PID and network namespaces") != std::string::npos;
}

ExerciseEntry edge_I_entry() {
    for (const ExerciseEntry& e : list_exercises())
        if (e.name == "edge_I") return e;
    FAIL("no edge_I in the grader's list");
    return {};
}

}  // namespace

TEST_CASE("A check passes only on the grader's own verdict: exit(0), _exit(0), a forged one",
          "[exercises][trust]") {
    for (const char* name : {"exit_in_check", "quick_exit_in_check", "forged_verdict"}) {
        const ExerciseResult r = grade_student(name).result;
        INFO(name << "\n" << all_output(r));
        CHECK(r.points() == 0.0);
        REQUIRE(r.checks.size() == 4);
        for (const CheckResult& c : r.checks) {
            CHECK(c.status == CheckStatus::Error);
            // exit status 0 (1 in the sanitizers' build, whose checks at exit end it so)
            CHECK(c.output.find("The check ended without a verdict (exit status ") !=
                  std::string::npos);
        }
        if (std::string(name) == "forged_verdict")
            CHECK(r.checks[0].output.find("Something else was written where the verdict goes") !=
                  std::string::npos);
    }
}

TEST_CASE("Code run when the module is loaded can neither forge nor hang the grade",
          "[exercises][trust]") {
    // Prints the grader's JSON with 1000 points, then exit(0): every check an error.
    const ExerciseResult forged = grade_student("exit_at_load").result;
    INFO(all_output(forged));
    CHECK(forged.points() == 0.0);
    CHECK(forged.max_points() == 10.0);
    REQUIRE(forged.checks.size() == 4);
    for (const CheckResult& c : forged.checks) {
        CHECK(c.status == CheckStatus::Error);
        CHECK(c.output.find("while your module was loaded") != std::string::npos);
    }
    // Stops its parent and its group, then waits forever: one time limit (0.5 s), not four.
    // Without namespaces of its own the parent it stops is the grader itself (then only
    // `shadelab grade`'s limit on the grader's whole run ends it): not tried there.
    if (isolated(grade_student("correct_printing").result)) {
        const Graded hung = grade_student("hang_at_load", "0.5");
        INFO(all_output(hung.result));
        CHECK(hung.result.points() == 0.0);
        for (const CheckResult& c : hung.result.checks) {
            CHECK(c.status == CheckStatus::TimedOut);
            CHECK(
                c.output.find("ran longer than the time limit of 0.5 s and was stopped while your "
                              "module was loaded") != std::string::npos);
        }
        CHECK(hung.seconds < 30.0);
    } else {
        WARN("no namespaces here: a SIGSTOP at load time would stop the grader; not tried");
    }
    // 1 GiB printed when loaded: the grader reads 16 KiB and closes the pipe, so that the
    // rest fails to be written (EPIPE) or ends the process (SIGPIPE); either way the grade ends
    // soon, and this file's right formula keeps its marks where its process went on.
    const Graded loud = grade_student("huge_output");
    INFO(all_output(loud.result));
    for (const CheckResult& c : loud.result.checks) {
        CHECK(c.output.size() < 8 * 1024);
        CHECK((c.status == CheckStatus::Passed ||
               c.output.find("Your code printed more than the grader reads (16 KiB)") !=
                   std::string::npos));
    }
    CHECK(loud.seconds < 30.0);
    // SIGPIPE ignored and printing forever: the writes fail, the process goes on; the output
    // bound ends it (the time limit, 120 s, would take four times as long as this allows).
    const Graded endless = grade_student("ignore_sigpipe");
    INFO(all_output(endless.result));
    CHECK(endless.result.points() == 0.0);
    for (const CheckResult& c : endless.result.checks) {
        CHECK(c.status == CheckStatus::Crashed);
        CHECK(c.output.find("Your code printed more than the grader reads (16 KiB) and was "
                            "stopped while your module was loaded") != std::string::npos);
    }
    CHECK(endless.seconds < 30.0);
}

TEST_CASE("Every graded entry must be a function of the student's module", "[exercises][trust]") {
    const ExerciseResult null = grade_student("own_bind_null").result;
    INFO(all_output(null));
    CHECK(null.points() == 0.0);
    for (const CheckResult& c : null.checks) {
        CHECK(c.status == CheckStatus::Error);
        CHECK(c.output.find("Your module gives no function for edge_I (its entry is empty)") !=
              std::string::npos);
    }
    const ExerciseResult outside = grade_student("own_bind_outside").result;
    INFO(all_output(outside));
    CHECK(outside.points() == 0.0);
    for (const CheckResult& c : outside.checks)
        CHECK(c.output.find("Your edge_I is not a function of your module (it points into ") !=
              std::string::npos);
}

TEST_CASE("A correct answer that prints from a global initialiser scores full marks",
          "[exercises][trust]") {
    const ExerciseResult r = grade_student("correct_printing").result;
    INFO(all_output(r));
    CHECK(r.points() == 10.0);
}

TEST_CASE("The sandbox: no new process, no file outside the scratch directory, no network",
          "[exercises][trust]") {
    // A daemon started at load time: refused, so the formula stays right and nothing is left.
    // (Root may always fork: where the checkout is closed to nobody and the code stays root,
    // the daemon runs, and only that the grade ends with every check answered is asked.)
    const ExerciseResult daemon = grade_student("daemon").result;
    INFO(all_output(daemon));
    if (daemon.sandbox.find("still root") == std::string::npos)
        CHECK(daemon.points() == 10.0);
    else
        CHECK(daemon.checks.size() == 4);
    CHECK(daemon.sandbox.find("no new processes") != std::string::npos);

    // A file outside the scratch directory and a connection to a port this test listens on.
    std::filesystem::create_directories(std::filesystem::path(SHADELAB_ESCAPE_FILE).parent_path());
    std::filesystem::remove(SHADELAB_ESCAPE_FILE);
    std::filesystem::permissions(std::filesystem::path(SHADELAB_ESCAPE_FILE).parent_path(),
                                 std::filesystem::perms::all);  // even for nobody, were it open
    const int listener = socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    REQUIRE(listener >= 0);
    const int one = 1;
    setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(SHADELAB_ESCAPE_PORT);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool listening =
        bind(listener, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && listen(listener, 8) == 0;
    const ExerciseResult escape = grade_student("escape").result;
    INFO(all_output(escape));
    const int accepted = accept(listener, nullptr, nullptr);
    close(listener);
    if (isolated(escape)) {
        CHECK(escape.points() == 10.0);
        CHECK_FALSE(std::filesystem::exists(SHADELAB_ESCAPE_FILE));
        CHECK(listening);
        CHECK(accepted < 0);
        CHECK(escape.sandbox.find("files read-only") != std::string::npos);
    } else {
        WARN("no namespaces here (" << escape.sandbox
                                    << "): the sandbox's files and network "
                                       "are not tested");
    }
    if (accepted >= 0) close(accepted);

    // 50 GB of memory: the memory limit (not under AddressSanitizer, which needs it all).
    if (!address_sanitizer()) {
        const Graded memory = grade_student("huge_memory");
        INFO(all_output(memory.result));
        CHECK(memory.result.points() == 0.0);
        for (const CheckResult& c : memory.result.checks)
            CHECK(c.output.find("std::bad_alloc") != std::string::npos);
        CHECK(memory.seconds < 60.0);
    }
}

TEST_CASE("A student's file naming the library's formulas is refused before it is built",
          "[exercises][trust]") {
    ExerciseEntry e;
    e.name = "edge_I";
    e.functions = {"edge_I"};
    const auto refused = [&](const std::string& text) {
        return refused_text(text, "edge_I.cpp", e, Language::English);
    };
    const std::string head = "#include <glm/vec3.hpp>\n#include \"shadelab/steps.h\"\n";
    // The library's own interpolation, qualified or through a using-directive.
    const std::string call = refused(
        head +
        "namespace student {\nglm::vec3 edge_I(glm::vec3 a, glm::vec3 b, "
        "shadelab::EdgeWeights w) {\n    return shadelab::interpolate_edge(a, b, w);\n}\n}\n");
    CHECK(call.find("edge_I.cpp is refused before it is built:") == 0);
    CHECK(call.find("edge_I.cpp:5: interpolate_edge is not yours to call") != std::string::npos);
    CHECK(refused(head + "using namespace shadelab;\n")
              .find("edge_I.cpp:3: the namespace shadelab may not be opened or renamed") !=
          std::string::npos);
    CHECK(refused(head + "namespace s = shadelab;\n").find("edge_I.cpp:3: the namespace") !=
          std::string::npos);
    CHECK_FALSE(refused(head + "auto r = &shadelab::reference_steps;\n").empty());
    // Headers other than the standard library's, GLM's and the contracts'.
    CHECK(refused("#include \"/dev/stdin\"\n")
              .find("edge_I.cpp:1: #include of /dev/stdin is "
                    "not allowed") != std::string::npos);
    CHECK_FALSE(refused("#include \"../../algorithms/src/steps.cpp\"\n").empty());
    CHECK_FALSE(refused("#include <shadelab/trace.h>\n").empty());
    CHECK_FALSE(refused("#define F \"/dev/stdin\"\n#include F\n").empty());
    CHECK_FALSE(refused("#include <dlfcn.h>\nvoid* p = dlsym(nullptr, \"x\");\n").empty());
    // Its own function of a formula's name, words in comments and strings: not refused.
    ExerciseEntry pn = e;
    pn.name = pn.functions[0] = "phong_normal";
    CHECK(refused_text(head + "// shadelab::phong_normal would do it\nnamespace student {\n"
                              "glm::vec3 phong_normal(glm::vec3 N_a) { return N_a; }\n"
                              "const char* s = \"interpolate_edge\";\n}\n",
                       "phong_normal.cpp", pn, Language::English)
              .empty());
    // No shipped starter is refused.
    for (const ExerciseEntry& x : list_exercises()) {
        std::ifstream in(std::filesystem::path(SHADELAB_SOURCE_DIR) / "lessons" / "exercises" /
                         x.name / x.starter);
        std::ostringstream text;
        text << in.rdbuf();
        INFO(x.name);
        CHECK(refused_text(text.str(), x.starter, x, Language::English).empty());
    }
}

namespace {

// The compiler on `text` against the exercises' include path alone (and GLM's), as a
// student's module is built: its exit status and words.
SubprocessResult compile_as_exercise(const std::string& name, const std::string& text) {
    const std::filesystem::path dir =
        std::filesystem::path(SHADELAB_STUDENTS).parent_path() / "contract";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / (name + ".cpp");
    std::ofstream(file) << text;
    SubprocessOptions options;
    options.time_limit = 120.0;
    return run_subprocess({"env", "LC_ALL=C", SHADELAB_CXX, "-std=c++20", "-fsyntax-only", "-I",
                           SHADELAB_EXERCISES_INCLUDE, "-I", SHADELAB_GLM_INCLUDE, file.string()},
                          options);
}

}  // namespace

TEST_CASE("A student's include path holds the contracts' types and no formula of the library",
          "[exercises][trust]") {
    const std::string contracts =
        "#include <glm/vec3.hpp>\n#include \"shadelab/steps.h\"\n"
        "#include \"shadelab/lighting.h\"\n#include \"shadelab/geometry.h\"\n";
    // The types a graded function takes and returns, and the table the bind fills: there.
    const SubprocessResult types = compile_as_exercise(
        "types",
        contracts +
            "#include \"shadelab/grading/module.h\"\n"
            "shadelab::EdgeWeights e{0.25f, 0.75f};\nshadelab::SpanWeights s{0.5f, 0.5f};\n"
            "shadelab::Material m;\nshadelab::FaceNormal f;\nshadelab::StepFunctions t{};\n"
            "float k = m.ambient_fraction + e.w_1 + s.w_b + f.area;\n");
    INFO(types.output);
    CHECK(types.exit_code() == 0);
    // The formulas: not declared there, so a call does not compile.
    const SubprocessResult calls = compile_as_exercise(
        "calls", contracts +
                     "glm::vec3 a(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {\n"
                     "    return shadelab::interpolate_edge(I_1, I_2, w);\n}\n"
                     "glm::vec3 b(glm::vec3 K_d, glm::vec3 L_p, float c) {\n"
                     "    return shadelab::lambert_diffuse(K_d, L_p, c);\n}\n"
                     "glm::vec3 c(const shadelab::Material& m, glm::vec3 d, glm::vec3 r) {\n"
                     "    return shadelab::ambient_term(m, d, r);\n}\n"
                     "auto d = &shadelab::reference_steps;\n");
    INFO(calls.output);
    CHECK(calls.exit_code() != 0);
    for (const char* f : {"interpolate_edge", "lambert_diffuse", "ambient_term", "reference_steps"})
        CHECK(calls.output.find("'" + std::string(f) + "' is not a member of 'shadelab'") !=
              std::string::npos);
    // The library's other headers are not there either.
    const SubprocessResult trace = compile_as_exercise("trace", "#include \"shadelab/trace.h\"\n");
    CHECK(trace.exit_code() != 0);
    CHECK(trace.output.find("shadelab/trace.h: No such file or directory") != std::string::npos);
    // No header of the package defines a function (the library's formulas were inline ones).
    for (const auto& f :
         std::filesystem::recursive_directory_iterator(SHADELAB_EXERCISES_INCLUDE)) {
        if (!f.is_regular_file()) continue;
        std::ifstream in(f.path());
        std::ostringstream text;
        text << in.rdbuf();
        INFO(f.path());
        CHECK(text.str().find("inline ") == std::string::npos);
    }
}

TEST_CASE("A header of a contract's name beside the student's file is refused",
          "[exercises][trust]") {
    const std::filesystem::path dir =
        std::filesystem::path(SHADELAB_STUDENTS).parent_path() / "shadowing";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "shadelab");
    std::ofstream(dir / "edge_I.cpp") << "#include \"shadelab/steps.h\"\n";
    const ExerciseEntry e = edge_I_entry();
    CHECK(refused_source(dir / "edge_I.cpp", e, Language::English).empty());
    std::ofstream(dir / "shadelab" / "steps.h") << "asm(\"nop\");\n";
    const std::string refused = refused_source(dir / "edge_I.cpp", e, Language::English);
    CHECK(refused.find("edge_I.cpp is refused before it is built:") != std::string::npos);
    CHECK(refused.find("shadelab/steps.h would be included in place of the exercise's "
                       "contract shadelab/steps.h: remove it") != std::string::npos);
}

TEST_CASE("The grader's results are checked against its own list of checks", "[exercises][trust]") {
    const ExerciseEntry e = edge_I_entry();
    REQUIRE(e.checks.size() == 4);
    CHECK(e.checks[0].id == "hand-worked cases");
    CHECK(e.checks[0].points == 2.0);
    CHECK(e.functions == std::vector<std::string>{"edge_I"});
    ExerciseResult r;
    r.exercise = "edge_I";
    for (const CheckEntry& c : e.checks)
        r.checks.push_back({c.id, c.points, c.points, CheckStatus::Passed, "", 0.0, c.id});
    CHECK_NOTHROW(check_against_list(r, e));
    ExerciseResult more = r;
    more.checks[0].points = 1000.0;
    CHECK_THROWS_WITH(check_against_list(more, e),
                      "check 1 (hand-worked cases) scores 1000 of 2 (passed)");
    ExerciseResult failed_with_points = r;
    failed_with_points.checks[1].status = CheckStatus::Failed;
    CHECK_THROWS_WITH(check_against_list(failed_with_points, e),
                      "check 2 (edge cases) scores 2 of 2 (failed)");
    ExerciseResult fewer = r;
    fewer.checks.pop_back();
    CHECK_THROWS_WITH(check_against_list(fewer, e), "3 checks, not 4");
    ExerciseResult renamed = r;
    renamed.checks[2].id = "easy cases";
    CHECK_THROWS_WITH(check_against_list(renamed, e),
                      Catch::StartsWith("check 3 (2000 generated cases against the reference) is "
                                        "named \"easy cases\""));
    ExerciseResult other = r;
    other.exercise = "lambert";
    CHECK_THROWS_WITH(check_against_list(other, e), "results for \"lambert\", not \"edge_I\"");
}

TEST_CASE("A compiler's first errors are shown, not its last lines", "[exercises][trust]") {
    std::string out =
        "[ 50%] Building CXX object CMakeFiles/edge_I.dir/edge_I.cpp.o\n"
        "edge_I.cpp: In function 'glm::vec3 student::edge_I(...)':\n"
        "edge_I.cpp:27:12: error: 'I_3' was not declared in this scope\n";
    for (int i = 0; i < 60; ++i) out += "note: candidate " + std::to_string(i) + "\n";
    const std::string shown = first_errors(out, 5);
    CHECK(shown ==
          "edge_I.cpp: In function 'glm::vec3 student::edge_I(...)':\n"
          "edge_I.cpp:27:12: error: 'I_3' was not declared in this scope\n"
          "note: candidate 0\nnote: candidate 1\nnote: candidate 2\n");
    CHECK(first_errors("no trouble\nat all\n", 1) == "at all\n");
}

TEST_CASE("No plausible wrong formula passes: clamps, 0^0, NaN at a corner, a missing L_p",
          "[exercises][trust]") {
    // edge_I clamped to [0, 1]: the generated intensities up to 3 and the render with every
    // light 2.5 times as bright.
    const ExerciseResult clamped = grade_student("clamped").result;
    INFO(all_output(clamped));
    CHECK(clamped.points() == 2.0);  // the hand-worked cases stay within [0, 1]
    for (const CheckResult& c : clamped.checks)
        if (c.id != "hand-worked cases") CHECK(c.status == CheckStatus::Failed);
    CHECK(clamped.checks[3].output.find("every light 2.5 times as bright") != std::string::npos);
    // K_t as exp(p log(1 − cos β)): NaN at p = 0, cos β = 1.
    const ExerciseResult exp_log = grade_student("transparency__exp_log").result;
    INFO(all_output(exp_log));
    CHECK(exp_log.points() < 10.0);
    for (const CheckResult& c : exp_log.checks)
        if (c.id == "edge cases") {
            CHECK(c.status == CheckStatus::Failed);
            CHECK(c.output.find("p = 0, cos β = 1") != std::string::npos);
        }
    // cos^n α gated on cos α >= 0: 0^0 = 1 at cos α = 0, n = 0.
    const ExerciseResult zero_power = grade_student("phong_specular__zero_power").result;
    INFO(all_output(zero_power));
    CHECK(zero_power.points() < 10.0);
    for (const CheckResult& c : zero_power.checks)
        if (c.id == "edge cases") CHECK(c.status == CheckStatus::Failed);
    // L_d without L_p: the render with a brighter light fails among the others.
    const ExerciseResult no_light = grade_student("lambert__no_light").result;
    INFO(all_output(no_light));
    CHECK(no_light.points() <= 4.0);
    CHECK(no_light.checks[3].status == CheckStatus::Failed);
}

TEST_CASE(
    "Feedback: a slip's hint only when it explains most failing cases; the starter named "
    "only when the file is the starter",
    "[exercises][trust]") {
    const ExerciseResult zero = grade_student("integer_division").result;
    INFO(all_output(zero));
    CHECK(zero.points() == 0.0);
    for (const CheckResult& c : zero.checks) {
        CHECK(c.output.find("look for an integer division") != std::string::npos);
        CHECK(c.output.find("starter") == std::string::npos);
    }
    const ExerciseResult rare = grade_student("rarely_mirror").result;
    INFO(all_output(rare));
    const CheckResult& generated = rare.checks[2];
    CHECK(generated.status == CheckStatus::Failed);
    CHECK(generated.output.find("mirror image") == std::string::npos);
    CHECK(generated.output.find("Hint: Compare with I_a = I_1 (y_p − y_2)/(y_1 − y_2)") !=
          std::string::npos);
}
