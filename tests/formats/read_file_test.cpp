// The one reader of whole input files (visualizer/formats/read_file.h), which the scene, OBJ,
// trace, lesson, progress, figure spec and scaling table readers all use: a device, a FIFO or
// a directory is refused at once with what it is (it used to be read without end: /dev/zero
// grew a buffer to gigabytes, a FIFO blocked for ever), a file beyond the limit is refused,
// and a name holding a NUL is refused rather than cut.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "shadelab/error.h"
#include "shadelab/formats/obj_file.h"
#include "shadelab/formats/read_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

namespace {

using Catch::Matchers::Contains;
using shadelab::ErrorCode;
using shadelab::InputError;
namespace fs = std::filesystem;

const fs::path kOut = fs::path(SHADELAB_BINARY_DIR) / "test-output/read-file";

InputError error_of(const std::function<void()>& read) {
    try {
        read();
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    throw;
}

// A FIFO of this test's own (its name carries the process id: runs at once do not meet).
fs::path make_fifo() {
    fs::create_directories(kOut);
    const fs::path fifo = kOut / ("fifo-" + std::to_string(::getpid()));
    fs::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    return fifo;
}

}  // namespace

TEST_CASE("read_whole_file: devices, FIFOs and directories are named, never read",
          "[formats][read-file]") {
    const shadelab::formats::FileLimit limit{"scene", 1000, "kTest"};
    const InputError dev =
        error_of([&] { (void)shadelab::formats::read_whole_file("/dev/zero", "z", limit); });
    CHECK(dev.code() == ErrorCode::MissingFile);
    CHECK(dev.message() == "is a device (character special file), expected a scene file");
    const fs::path fifo = make_fifo();
    CHECK(error_of([&] { (void)shadelab::formats::read_whole_file(fifo, "f", limit); }).message() ==
          "is a FIFO (named pipe), expected a scene file");
    CHECK(error_of([&] { (void)shadelab::formats::read_whole_file(kOut, "d", limit); }).message() ==
          "is a directory, expected a scene file");
    CHECK(error_of([&] {
              (void)shadelab::formats::read_whole_file(kOut / "none.json", "n", limit);
          }).message() == "cannot open the scene file, expected an existing file");
    fs::remove(fifo);
}

TEST_CASE("read_whole_file: the limit, the bytes, and a NUL in the name", "[formats][read-file]") {
    fs::create_directories(kOut);
    const fs::path file = kOut / "bytes.txt";
    {
        std::ofstream out(file, std::ios::binary);
        out << std::string(100, 'x') << '\0' << "end";
    }
    const std::string bytes =
        shadelab::formats::read_whole_file(file, "b", {"table", 104, "kTest"});
    CHECK(bytes.size() == 104);
    CHECK(bytes.substr(100) == std::string("\0end", 4));
    const InputError big = error_of([&] {
        (void)shadelab::formats::read_whole_file(file, "b", {"table", 103, "kTest"});
    });
    CHECK(big.code() == ErrorCode::LimitExceeded);
    CHECK(big.message() == "table file of 104 bytes, expected at most 103 (kTest)");
    // "bytes.txt\0.json" would open bytes.txt: refused.
    const fs::path with_nul(file.string() + std::string("\0.json", 6));
    CHECK_THAT(error_of([&] {
                   (void)shadelab::formats::read_whole_file(with_nul, "b", {"scene", 1000, "k"});
               }).message(),
               Contains("holds a NUL byte"));
}

TEST_CASE("Every formats reader refuses a device or a directory by what it is",
          "[formats][read-file]") {
    // The trace reader used to read /dev/null as an empty trace and a directory by its own
    // check; the scene reader said a device "does not exist".
    fs::create_directories(kOut);
    CHECK(error_of([] { (void)shadelab::formats::read_trace("/dev/null"); }).message() ==
          "is a device (character special file), expected a trace file");
    CHECK(error_of([] { (void)shadelab::formats::read_trace(kOut); }).message() ==
          "is a directory, expected a trace file");
    CHECK(error_of([] { (void)shadelab::load_scene("/dev/null"); }).message() ==
          "is a device (character special file), expected a scene file");
    CHECK(error_of([] { (void)shadelab::load_scene(kOut); }).message() ==
          "is a directory, expected a scene file");
    CHECK(error_of([] { (void)shadelab::load_obj("/dev/zero"); }).message() ==
          "is a device (character special file), expected an OBJ file");
    const fs::path fifo = make_fifo();
    CHECK(error_of([&] { (void)shadelab::formats::read_trace(fifo); }).message() ==
          "is a FIFO (named pipe), expected a trace file");
    fs::remove(fifo);
}
