// Output files through a temporary file and a rename (visualizer/formats/output_file.h): a
// name as long as the system allows (255 bytes) is written, its temporary name cut to fit; a
// write ended by SIGINT, SIGTERM or SIGHUP leaves no temporary, and one a killed writer left is
// removed by the next writer of the same output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "shadelab/formats/output_file.h"

namespace fs = std::filesystem;

TEST_CASE("An output name of 241 to 255 bytes is written (its temporary name fits)",
          "[formats][output]") {
    const fs::path dir = fs::path(SHADELAB_BINARY_DIR) / "test-output/output-file";
    fs::create_directories(dir);
    for (const std::size_t length : {240u, 241u, 250u, 255u}) {
        INFO("a name of " << length << " bytes");
        const fs::path file = dir / (std::string(length - 4, 'n') + ".txt");
        fs::remove(file);
        shadelab::formats::write_output_file(file, "written " + std::to_string(length));
        std::ifstream in(file, std::ios::binary);
        CHECK(std::string(std::istreambuf_iterator<char>(in), {}) ==
              "written " + std::to_string(length));
        // Written twice: the second time through a temporary beside the existing file.
        shadelab::formats::write_output_file(file, "again");
        std::ifstream again(file, std::ios::binary);
        CHECK(std::string(std::istreambuf_iterator<char>(again), {}) == "again");
        fs::remove(file);
    }
    // Nothing is left behind: no hidden temporary file.
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string()[0] != '.');
}

namespace {

std::string contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> hidden_entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string()[0] == '.') names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(SHADELAB_BINARY_DIR) / "test-output" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

int g_signal = 0;  // the signal the child's SIGXFSZ handler turns into

extern "C" void raise_test_signal(int) {
    ::raise(g_signal);
}

}  // namespace

TEST_CASE("A write ended by SIGINT, SIGTERM or SIGHUP leaves no temporary file",
          "[formats][output]") {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        INFO("signal " << sig << " (" << strsignal(sig) << ")");
        const fs::path dir = fresh_dir("output-file-signal-" + std::to_string(sig));
        const fs::path file = dir / "kept.txt";
        std::ofstream(file) << "as it was";
        // The child is stopped inside its write, for sure and without waiting: its files may
        // not pass 4 kB, so the kernel sends SIGXFSZ when the 64 kB write reaches that, and the
        // child turns SIGXFSZ into `sig` (the test harness's own handlers are reset first).
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            for (const int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, SIG_DFL);
            g_signal = sig;
            std::signal(SIGXFSZ, raise_test_signal);
            const rlimit limit{4096, 4096};
            ::setrlimit(RLIMIT_FSIZE, &limit);
            try {
                shadelab::formats::write_output_file(file, std::string(65536, 'x'));
            } catch (...) {
                ::_exit(3);
            }
            ::_exit(0);
        }
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        // Ended by the signal itself (not an exit), the output as it was, and no temporary.
        CHECK(WIFSIGNALED(status));
        CHECK((WIFSIGNALED(status) ? WTERMSIG(status) : 0) == sig);
        CHECK(contents(file) == "as it was");
        CHECK(hidden_entries(dir).empty());
    }
}

TEST_CASE("The next write of an output removes the temporaries of its writers that were killed",
          "[formats][output]") {
    // SIGKILL cannot be handled: what it leaves is removed by the next writer of the same file,
    // once no process of that PID runs.
    const fs::path dir = fresh_dir("output-file-stale");
    const pid_t dead = ::fork();
    REQUIRE(dead >= 0);
    if (dead == 0) ::_exit(0);
    REQUIRE(::waitpid(dead, nullptr, 0) == dead);  // reaped: no process of that PID now
    const std::string d = std::to_string(dead);
    const std::string live = std::to_string(::getppid());  // whoever started the test
    const std::string self = std::to_string(::getpid());
    const std::string long_name = std::string(250, 'n') + ".txt";
    // A temporary of the long name is cut to 255 bytes: ".nnn…n.tmp-PID-7".
    const std::string long_temp = [&] {
        const std::string suffix = ".tmp-" + d + "-7";
        return "." + long_name.substr(0, 255 - 1 - suffix.size()) + suffix;
    }();
    REQUIRE(long_temp.size() == 255);
    const std::vector<std::string> made = {
        ".out.txt.tmp-" + d + "-0",      ".out.txt.tmp-" + d + "-12",
        ".out.txt.tmp-" + live + "-0",   ".out.txt.tmp-" + self + "-99",
        ".other.txt.tmp-" + d + "-0",    ".out.txt.tmp-x-0",
        ".out.txt.tmp-" + d + "-0.keep", long_temp};
    for (const std::string& name : made) std::ofstream(dir / name) << "left";

    shadelab::formats::write_output_file(dir / "out.txt", "new");
    CHECK(contents(dir / "out.txt") == "new");
    // The dead writer's two temporaries of out.txt are gone; a running process's, this
    // process's own, another output's and names that are no temporary stay.
    std::vector<std::string> kept = {
        ".out.txt.tmp-" + live + "-0",   ".out.txt.tmp-" + self + "-99",
        ".other.txt.tmp-" + d + "-0",    ".out.txt.tmp-x-0",
        ".out.txt.tmp-" + d + "-0.keep", long_temp};
    std::sort(kept.begin(), kept.end());
    CHECK(hidden_entries(dir) == kept);

    // The long name's writer removes the cut temporary.
    shadelab::formats::write_output_file(dir / long_name, "long");
    CHECK(!fs::exists(dir / long_temp));
    CHECK(contents(dir / long_name) == "long");
}
