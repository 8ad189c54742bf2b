// The grading module's seams on their own: a child process (exit status, output, the time
// limit that ends the child's whole process group, the output bound) and the grader's list of
// exercises written and read back as JSON lines.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "shadelab/grading/exercise_list.h"
#include "shadelab/grading/subprocess.h"

namespace {

using namespace shadelab::exercises;

// Whether process `pid` still runs: gone, or a zombie nobody has reaped yet, is not running.
bool running(int pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text;
    if (!std::getline(stat, text)) return false;
    const std::size_t paren = text.rfind(')');
    return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z';
}

// Whether it still runs after a second (a killed process ends soon, not at once).
bool still_running(int pid) {
    for (int i = 0; i < 100 && running(pid); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return running(pid);
}

}  // namespace

TEST_CASE("A program's exit status and output, standard error included", "[exercises]") {
    const SubprocessResult r = run_subprocess({"sh", "-c", "echo out; echo err >&2; exit 3"});
    REQUIRE(r.started);
    CHECK(r.exited());
    CHECK(r.exit_code() == 3);
    CHECK(r.shell_status() == 3);
    CHECK(r.output == "out\nerr\n");
    CHECK_FALSE(r.timed_out);

    SubprocessOptions quiet;
    quiet.capture_stderr = false;
    CHECK(run_subprocess({"sh", "-c", "echo out; echo err >&2"}, quiet).output == "out\n");

    const SubprocessResult missing = run_subprocess({"/no/such/program"});
    CHECK(missing.shell_status() == 127);
    CHECK(missing.output == "cannot run /no/such/program\n");

    const SubprocessResult killed = run_subprocess({"sh", "-c", "kill -SEGV $$"});
    CHECK(killed.signaled());
    CHECK(killed.signal() == SIGSEGV);
    CHECK(killed.shell_status() == 128 + SIGSEGV);

    std::string output;
    CHECK(run_program({"sh", "-c", "echo a; exit 2"}, output) == 2);
    CHECK(output == "a\n");
}

TEST_CASE("The time limit ends the child and what it started, the output is bounded",
          "[exercises]") {
    // The shell starts a sleep of its own and waits: both are in the child's process group.
    SubprocessOptions limited;
    limited.time_limit = 0.5;
    const SubprocessResult r = run_subprocess({"sh", "-c", "sleep 30 & echo $!; wait"}, limited);
    CHECK(r.timed_out);
    CHECK(r.signaled());
    CHECK(r.seconds >= 0.5);
    CHECK(r.seconds < 10.0);
    const int grandchild = std::stoi(r.output);
    CHECK_FALSE(still_running(grandchild));

    SubprocessOptions bounded;
    bounded.max_output = 1000;
    const SubprocessResult big = run_subprocess({"head", "-c", "100000", "/dev/zero"}, bounded);
    CHECK(big.signal() == SIGPIPE);  // past the bound the pipe is closed: no endless reading
    CHECK(big.output.size() == 1000);
    CHECK(big.truncated);
    bounded.max_output = 100000;
    CHECK_FALSE(run_subprocess({"head", "-c", "100000", "/dev/zero"}, bounded).truncated);

    // A child that ignores SIGPIPE and writes forever: with a time limit, the bound ends it.
    SubprocessOptions both;
    both.time_limit = 120.0;
    both.max_output = 1000;
    const SubprocessResult endless = run_in_subprocess(
        [] {
            signal(SIGPIPE, SIG_IGN);
            const char line[] = "still printing\n";
            for (;;)
                if (write(1, line, sizeof line - 1) < 0) continue;
            return 0;
        },
        both);
    CHECK(endless.cut_off);
    CHECK(endless.truncated);
    CHECK_FALSE(endless.timed_out);
    CHECK(endless.signal() == SIGKILL);
    CHECK(endless.output.size() == 1000);
    CHECK(endless.output.compare(0, 15, "still printing\n") == 0);
    CHECK(endless.seconds < 60.0);
    // Within the bound nothing is cut.
    const SubprocessResult quiet = run_subprocess({"sh", "-c", "echo done"}, both);
    CHECK_FALSE(quiet.cut_off);
    CHECK(quiet.exit_code() == 0);
}

TEST_CASE("A function run in a fork exits with what it returns", "[exercises]") {
    const SubprocessResult r = run_in_subprocess([] {
        std::printf("from the child\n");
        return 5;
    });
    CHECK(r.exit_code() == 5);
    CHECK(r.output == "from the child\n");
}

TEST_CASE("The exercise list reads back as written, other lines passed over", "[exercises]") {
    const ExerciseEntry odd{"odd",
                            "odd.cpp",
                            "a \"quoted\" \\ title",
                            "日本語の題",
                            7.5,
                            {{"hand-worked cases", 2.0}, {"edge cases", 5.5}},
                            {"odd_x", "odd_y"}};
    const std::string text = "a warning on stderr\n" + to_json(odd) + "\n{\"starter\": \"x\"}\n" +
                             to_json({"edge_I", "edge_I.cpp", "I_a", "I_a の式", 10.0, {}, {}}) +
                             "\n";
    const std::vector<ExerciseEntry> list = exercise_list_from_json(text);
    REQUIRE(list.size() == 2);
    CHECK(list[0].name == "odd");
    CHECK(list[0].starter == "odd.cpp");
    CHECK(list[0].title_en == odd.title_en);
    CHECK(list[0].title_ja == odd.title_ja);
    CHECK(list[0].points == 7.5);
    REQUIRE(list[0].checks.size() == 2);
    CHECK(list[0].checks[1].id == "edge cases");
    CHECK(list[0].checks[1].points == 5.5);
    CHECK(list[0].functions == std::vector<std::string>{"odd_x", "odd_y"});
    CHECK(list[1].name == "edge_I");
    CHECK(list[1].points == 10.0);
    CHECK(find_entry(list, "edge_I", shadelab::Language::English).starter == "edge_I.cpp");
    CHECK_THROWS_WITH(find_entry(list, "no_such", shadelab::Language::English),
                      Catch::Contains("no such exercise; the exercises are: odd, edge_I"));
}
