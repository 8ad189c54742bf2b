// The inputs the fuzz targets found (tests/fuzz, docs/fuzzing.md), kept as regression tests in
// the normal suite. Every file in tests/formats/data/fuzz goes to its reader by extension
// (.json scenes, .obj meshes, .sltrace traces) and must either load or throw InputError with
// a message that names the file. The findings then get their exact code and message.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "shadelab/error.h"
#include "shadelab/formats/obj_file.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/formats/trace_file.h"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using shadelab::ErrorCode;
using shadelab::InputError;

const std::filesystem::path kData =
    std::filesystem::path(SHADELAB_SOURCE_DIR) / "tests/formats/data/fuzz";

// Reads `file` with the reader its extension names; false when no reader reads it.
bool read_input(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext == ".json") {
        (void)shadelab::load_scene(file);
    } else if (ext == ".obj") {
        (void)shadelab::load_obj(file);
    } else if (ext == ".sltrace") {
        (void)shadelab::formats::read_trace(file);
    } else {
        return false;
    }
    return true;
}

// The error reading the file named `name` in tests/formats/data/fuzz; fails when it loads.
InputError error_of(const std::string& name) {
    try {
        read_input(kData / name);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << name);
    throw;  // unreachable: FAIL throws
}

const std::filesystem::path kOut = std::filesystem::path(SHADELAB_BINARY_DIR) / "test-output/fuzz";

// Writes `trace` to test-output/fuzz/NAME and returns the error reading it back.
InputError trace_error(const shadelab::Trace& trace, const std::string& name) {
    std::filesystem::create_directories(kOut);
    shadelab::formats::write_trace(kOut / name, trace);
    try {
        (void)shadelab::formats::read_trace(kOut / name);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << name);
    throw;  // unreachable: FAIL throws
}

}  // namespace

TEST_CASE("Every input kept from fuzzing loads or is an InputError naming its file",
          "[formats][fuzz]") {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kData))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    REQUIRE(!files.empty());
    for (const auto& file : files) {
        INFO(file.string());
        bool known = true;
        try {
            known = read_input(file);
        } catch (const InputError& e) {
            CHECK(!e.message().empty());
            // An OBJ file's error names the OBJ file, then the scene ("(named by SCENE: ...)").
            CHECK_THAT(std::string(e.what()), Contains(file.string()));
        }
        CHECK(known);  // an extension no reader reads is a misplaced file
    }
}

TEST_CASE("The probes kept from fuzzing get their exact codes and messages", "[formats][fuzz]") {
    const std::string dir = kData.string() + "/";
    SECTION("OBJ: lone CR line ends, tags, points, relative indices, `vp` and `vw` load") {
        CHECK(shadelab::load_obj(kData / "obj_lone_cr.obj").triangles.size() == 1);
        CHECK(shadelab::load_obj(kData / "obj_tags_relative.obj").triangles.size() == 2);
    }
    SECTION("OBJ: index 2147483648 is read, then refused as out of range") {
        const InputError e = error_of("obj_index_2147483648.obj");
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK(std::string(e.what()) ==
              dir +
                  "obj_index_2147483648.obj:4: face vertex 1 refers to vertex 2147483648, "
                  "expected 1..3 (the file has 3 `v` lines)");
    }
    SECTION("scene: the OBJ's error names the OBJ line, then the scene's pointer") {
        const InputError e = error_of("scene_obj_index.json");
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK_THAT(std::string(e.what()),
                   StartsWith(dir + "obj_index_2147483648.obj:4: face vertex 1 refers to vertex "
                                    "2147483648"));
        CHECK_THAT(std::string(e.what()),
                   Contains("(named by " + dir + "scene_obj_index.json: /objects/0/file)"));
    }
    SECTION("scene: JSON nested 70 deep stops at kMaxJsonDepth, with line and column") {
        const InputError e = error_of("scene_deep.json");
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK(std::string(e.what()) ==
              dir +
                  "scene_deep.json:1:74: JSON nested deeper than 64 "
                  "levels (kMaxJsonDepth in shadelab/formats/scene_file.h)");
    }
    SECTION("trace: 21 bytes (magic, version, section count, 5 more) end before the checksum") {
        // Found by fuzz_trace: a file of 20..23 bytes passed the length check made before
        // the section count, and the section walk started 4 bytes past the end of the bytes
        // it may read (the file less its checksum): a heap read beyond the buffer.
        const InputError e = error_of("trace_21_bytes.sltrace");
        CHECK(e.code() == ErrorCode::Truncated);
        CHECK(std::string(e.what()) == dir + "trace_21_bytes.sltrace: ends before its checksum");
    }
    SECTION("trace: every length of a 64-byte trace start is refused, never read past its end") {
        std::vector<std::uint8_t> bytes(64, 0);
        const std::uint8_t head[16] = {'S', 'L', 'T', 'R', 'A', 'C', 'E', 0,
                                       2,   0,   0,   0,   13,  0,   0,   0};
        std::copy(std::begin(head), std::end(head), bytes.begin());
        for (std::size_t n = 0; n <= bytes.size(); ++n) {
            INFO(n << " bytes");
            try {
                (void)shadelab::formats::parse_trace(bytes.data(), n, "cut");
                FAIL("loaded");
            } catch (const InputError& e) {
                CHECK((e.code() == ErrorCode::Truncated || e.code() == ErrorCode::Corrupt));
                CHECK_THAT(std::string(e.what()), StartsWith("cut: "));
            }
        }
    }
    // Traces are binary (and *.sltrace is ignored by git): these two are written at test time
    // with write_trace, so their checksum is valid and only validate_trace can refuse them.
    SECTION("trace: a valid checksum over a zero width still fails validation") {
        shadelab::Trace t;
        t.header.width = 0;
        t.header.height = 9;
        const InputError e = trace_error(t, "trace_zero_width.sltrace");
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(std::string(e.what()) == (kOut / "trace_zero_width.sltrace").string() +
                                           ": image size 0x9 is not 1..65535 per side");
    }
    SECTION("trace: 4294967295 lights in the header") {
        shadelab::Trace t;
        t.header.width = 12;
        t.header.height = 9;
        t.header.light_count = 0xFFFFFFFFu;
        const InputError e = trace_error(t, "trace_light_count.sltrace");
        CHECK(e.code() == ErrorCode::Corrupt);
        CHECK(std::string(e.what()) == (kOut / "trace_light_count.sltrace").string() +
                                           ": 4294967295 lights; at most 8 are supported");
    }
}
