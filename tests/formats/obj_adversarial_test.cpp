// OBJ files that used to load with wrong data and no word, and the adversarial list: each
// loads correctly or fails with its code at FILE:LINE (visualizer/formats/obj_file.h).
// The files are written at test time, so that bytes such as a BOM, a NUL or CRLF line ends
// stay exactly as meant.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/obj_file.h"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using shadelab::ErrorCode;
using shadelab::InputError;
using shadelab::Mesh;

const std::filesystem::path kOut = std::filesystem::path(SHADELAB_BINARY_DIR) / "test-output/obj";

// Writes `bytes` to test-output/obj/NAME and returns the path.
std::filesystem::path obj_file(const std::string& name, const std::string& bytes) {
    std::filesystem::create_directories(kOut);
    const auto file = kOut / name;
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    return file;
}

Mesh load(const std::string& name, const std::string& bytes) {
    return shadelab::formats::load_obj(obj_file(name, bytes));
}

InputError obj_error(const std::string& name, const std::string& bytes) {
    try {
        load(name, bytes);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << name);
    throw;  // unreachable: FAIL throws
}

// The place of an error on line `line` of NAME.
std::string at(const std::string& name, int line) {
    return (kOut / name).string() + ":" + std::to_string(line);
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST_CASE("A UTF-8 byte order mark is skipped: the first vertex and every index stay",
          "[formats][obj]") {
    const Mesh m = load("bom.obj", "\xEF\xBB\xBFv 5 6 7\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    REQUIRE(m.positions.size() == 3);
    CHECK(m.positions[0] == glm::vec3(5, 6, 7));
    REQUIRE(m.triangles.size() == 1);
    CHECK(m.triangles[0] == shadelab::Triangle{0, 1, 2});
}

TEST_CASE("A coordinate that is not a decimal number is a located error",
          "[formats][obj][errors]") {
    SECTION("hexadecimal: strtod reads 16, tinyobjloader reads 0") {
        const InputError e = obj_error("hex.obj", "v 0x10 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == at("hex.obj", 1));
        CHECK_THAT(e.message(), Contains("not a number") && Contains("\"0x10\""));
    }
    SECTION("a comma for a decimal point") {
        const InputError e = obj_error("comma.obj", kTriangle + "v 1,5 0 0\nf 1 2 3\n");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == at("comma.obj", 4));
    }
    SECTION("1e400, nan, inf are not finite") {
        for (const std::string word : {"1e400", "nan", "inf", "-infinity"}) {
            const InputError e = obj_error("special.obj", kTriangle + "v 0 " + word + " 0\n");
            CHECK(e.code() == ErrorCode::BadGeometry);
            CHECK(e.place() == at("special.obj", 4));
            CHECK_THAT(e.message(), Contains("not finite") && Contains(word));
        }
    }
    SECTION("in a normal") {
        const InputError e = obj_error("vn_nan.obj", kTriangle + "vn 0 0 nan\nf 1//1 2//1 3//1\n");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK(e.place() == at("vn_nan.obj", 4));
    }
    SECTION("a vertex without coordinates, which tinyobjloader would skip") {
        const InputError e = obj_error("bare_v.obj", "v\n" + kTriangle + "f 1 2 3\n");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == at("bare_v.obj", 1));
    }
}

TEST_CASE("Normals too long or too short for float arithmetic keep their direction",
          "[formats][obj]") {
    SECTION("vn 3e38 3e38 3e38: its length overflows a float") {
        const Mesh m = load("huge_vn.obj", kTriangle + "vn 3e38 3e38 3e38\nf 1//1 2//1 3//1\n");
        REQUIRE(m.normals.size() == 3);
        CHECK(glm::length(m.normals[0]) > 1.0f);
        CHECK(std::isfinite(glm::length(m.normals[0])));
        CHECK(glm::normalize(m.normals[0]).x == Approx(0.57735f));
        CHECK(glm::normalize(m.normals[0]).z == Approx(0.57735f));
    }
    SECTION("vn 1e-30 0 0: its square underflows") {
        const Mesh m = load("tiny_vn.obj", kTriangle + "vn 1e-30 0 0\nf 1//1 2//1 3//1\n");
        REQUIRE(m.normals.size() == 3);
        CHECK(m.normals[1] == glm::vec3(1, 0, 0));
    }
    SECTION("an ordinary normal is kept bit for bit") {
        const Mesh m = load("plain_vn.obj", kTriangle + "vn 0.1 0.2 0.3\nf 1//1 2//1 3//1\n");
        REQUIRE(m.normals.size() == 3);
        CHECK(m.normals[2] == glm::vec3(0.1f, 0.2f, 0.3f));
    }
    SECTION("vn 0 0 0 is still an error on its line") {
        const InputError e = obj_error("zero_vn.obj", kTriangle + "vn 0 0 0\nf 1//1 2//1 3//1\n");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK(e.place() == at("zero_vn.obj", 4));
    }
}

TEST_CASE("A NUL byte is an error on its own line, and later lines keep their numbers",
          "[formats][obj][errors]") {
    SECTION("inside a face") {
        const InputError e =
            obj_error("nul_face.obj", kTriangle + "f 1 2" + std::string(1, '\0') + " 3\n");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == at("nul_face.obj", 4));
        CHECK_THAT(e.message(), Contains("NUL byte at column 6"));
    }
    SECTION("in a vertex") {
        const InputError e = obj_error("nul_v.obj", "v 0 0 0" + std::string(1, '\0') + "5\n");
        CHECK(e.place() == at("nul_v.obj", 1));
    }
}

TEST_CASE("Face indices: each bad one is a located error", "[formats][obj][errors]") {
    struct Case {
        const char* face;
        ErrorCode code;
        const char* words;
    };
    const Case cases[] = {
        {"f 0 1 2", ErrorCode::BadReference, "vertex index 0"},
        {"f -4 -2 -1", ErrorCode::BadReference, "relative vertex index -4 points before the first"},
        {"f 1 2 4", ErrorCode::BadReference, "refers to vertex 4, expected 1..3"},
        {"f 1 2 99999999999", ErrorCode::BadReference, "too large"},
        {"f 1 2 x", ErrorCode::ParseError, "not an integer"},
        {"f 1 2 3x", ErrorCode::ParseError, "not an integer"},
        {"f 1//1 2//1 3//2", ErrorCode::BadReference, "refers to normal 2, expected 1..1"},
        {"f 1//-2 2//-1 3//-1", ErrorCode::BadReference,
         "relative normal index -2 points before the first"},
        {"f 1//0 2//1 3//1", ErrorCode::BadReference, "normal index 0"},
        {"f 1/0/1 2/1/1 3/1/1", ErrorCode::BadReference, "texture index 0"},
        {"f 1/1/1/1 2 3", ErrorCode::ParseError, "more than 3 parts"},
    };
    for (const Case& c : cases) {
        INFO(c.face);
        const InputError e = obj_error("bad_face.obj", kTriangle + "vn 0 0 1\n" + c.face + "\n");
        CHECK(e.code() == c.code);
        CHECK(e.place() == at("bad_face.obj", 5));
        CHECK_THAT(e.message(), Contains(c.words));
    }
}

TEST_CASE("Relative indices resolve against the records read so far", "[formats][obj]") {
    const Mesh m = load("relative.obj",
                        kTriangle + "vn 0 0 1\nf -3//-1 -2//-1 -1//-1\n" + "v 5 5 5\nf -4 -3 -1\n");
    REQUIRE(m.triangles.size() == 2);
    CHECK(m.triangles[0] == shadelab::Triangle{0, 1, 2});
    CHECK(m.triangles[1] == shadelab::Triangle{0, 1, 3});
}

TEST_CASE("Faces of 0, 1, 2 or 20 vertices are errors on their line", "[formats][obj][errors]") {
    for (int n : {0, 1, 2, 4, 20}) {
        INFO(n);
        std::string face = "f";
        for (int k = 0; k < n; ++k) face += " " + std::to_string(k % 3 + 1);
        const InputError e = obj_error("arity.obj", kTriangle + face + "\n");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK(e.place() == at("arity.obj", 4));
        CHECK_THAT(e.message(), StartsWith("face with " + std::to_string(n) + " vertices"));
    }
}

TEST_CASE("Line ends and long lines: CRLF, no final newline, a 1 MB line", "[formats][obj]") {
    SECTION("CRLF") {
        const Mesh m = load("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
        CHECK(m.positions.size() == 3);
        CHECK(m.triangles.size() == 1);
        const InputError e =
            obj_error("crlf_bad.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 4\r\n");
        CHECK(e.place() == at("crlf_bad.obj", 4));
    }
    SECTION("no newline after the last face") {
        const Mesh m = load("no_eol.obj", kTriangle + "f 1 2 3");
        CHECK(m.triangles.size() == 1);
    }
    SECTION("a 1 MB comment loads; a 1 MB face is an error, echoed short") {
        const std::string long_comment = "# " + std::string(1 << 20, 'x') + "\n";
        const Mesh m = load("long_comment.obj", long_comment + kTriangle + "f 1 2 3\n");
        CHECK(m.triangles.size() == 1);
        const std::string long_face = "f 1 2 3" + std::string(1 << 20, '1') + "\n";
        const InputError e = obj_error("long_face.obj", kTriangle + long_face);
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK(e.place() == at("long_face.obj", 4));
        CHECK(e.message().size() < 300);
    }
}
