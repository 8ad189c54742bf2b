// Scene files from the probing: nesting, echoed values and names, float checks made on the
// value the rasterizer will use, and parsing time linear in the length of an array
// (visualizer/formats/scene_file.h, docs/scene-format.md "Limits" and "Error messages").
#include <catch2/catch.hpp>

#include <string>

#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using shadelab::ErrorCode;
using shadelab::InputError;
using shadelab::Scene;

std::string scene_text(const std::string& objects, const std::string& extra = "") {
    return R"({"format": "shadelab-scene", "version": 1, "lights": [],)" + extra +
           R"("objects": )" + objects + "}";
}
const std::string kOneSphere = R"([{"type": "sphere", "radius": 1}])";

Scene parse(const std::string& text) {
    return shadelab::formats::parse_scene(text, "t.json", ".");
}

InputError parse_error(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    throw;  // unreachable: FAIL throws
}

std::string nested(std::size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

}  // namespace

TEST_CASE("JSON nested deeper than kMaxJsonDepth is refused before it is parsed",
          "[formats][errors]") {
    STATIC_REQUIRE(shadelab::formats::kMaxJsonDepth == 64);
    SECTION("100 000 deep, the whole document") {
        const InputError e = parse_error(nested(100000));
        CHECK(e.code() == ErrorCode::LimitExceeded);
        CHECK(e.place() == "t.json:1:65");  // the 65th bracket
        CHECK(e.message() ==
              "JSON nested deeper than 64 levels (kMaxJsonDepth in "
              "shadelab/formats/scene_file.h)");
    }
    SECTION("in /image, /name or /description, on line 2") {
        for (const std::string key : {"image", "name", "description"}) {
            INFO(key);
            const InputError e =
                parse_error(scene_text(kOneSphere, "\n\"" + key + "\": " + nested(100000) + ","));
            CHECK(e.code() == ErrorCode::LimitExceeded);
            CHECK_THAT(e.place(), StartsWith("t.json:2:"));
        }
    }
    SECTION("brackets inside strings do not count") {
        const Scene s = parse(scene_text(kOneSphere, R"("name": ")" + nested(1000) + R"(",)"));
        CHECK(s.name.size() == 2000);
    }
    SECTION("64 levels are allowed (and then read as the wrong type)") {
        const InputError e = parse_error(scene_text(kOneSphere, R"("name": )" + nested(63) + ","));
        CHECK(e.code() == ErrorCode::WrongType);
        CHECK(e.place() == "t.json: /name");
        CHECK(e.message().size() < 200);
    }
}

TEST_CASE("Echoed keys, values and names are cut to 60 characters and escaped",
          "[formats][errors]") {
    SECTION("a 1 MB unknown key") {
        const std::string key(1 << 20, 'k');
        const InputError e = parse_error(scene_text(kOneSphere, "\"" + key + "\": 1,"));
        CHECK(e.code() == ErrorCode::UnknownKey);
        CHECK(e.place() == "t.json: /" + std::string(60, 'k') + "…");
        CHECK_THAT(e.message(), Contains("got \"" + std::string(60, 'k') + "…\""));
        CHECK(std::string(e.what()).size() < 400);
    }
    SECTION("a 1 MB string of the wrong type") {
        const InputError e = parse_error(scene_text(
            kOneSphere, R"("image": {"width": ")" + std::string(1 << 20, '9') + R"("},)"));
        CHECK(e.code() == ErrorCode::WrongType);
        CHECK_THAT(e.message(), EndsWith("got a string \"" + std::string(60, '9') + "…\""));
    }
    SECTION("a large array of the wrong type") {
        std::string many = "[0";
        for (int i = 1; i < 20000; ++i) many += ",0";
        const InputError e = parse_error(scene_text(kOneSphere, R"("image": )" + many + "],"));
        CHECK(e.code() == ErrorCode::WrongType);
        CHECK_THAT(e.message(), Contains("an array of 20000 elements [0,0,0,"));
        CHECK_THAT(e.message(), EndsWith("…"));
        CHECK(e.message().size() < 200);
    }
    SECTION("20 000 material names are not listed in a bad reference") {
        std::string materials = "[";
        for (int i = 0; i < 20000; ++i)
            materials += (i ? ",{\"name\": \"m" : "{\"name\": \"m") + std::to_string(i) + "\"}";
        materials += "]";
        const InputError e =
            parse_error(scene_text(R"([{"type": "sphere", "radius": 1, "material": "nope"}])",
                                   R"("materials": )" + materials + ","));
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK(e.place() == "t.json: /objects/0/material");
        CHECK_THAT(e.message(), Contains("\"m0\", \"m1\"") && Contains("… 20000 names") &&
                                    Contains("index in [0, 19999]"));
        CHECK(e.message().size() < 400);
    }
    SECTION("control characters in a name are escaped") {
        const InputError e = parse_error(
            scene_text(R"([{"type": "sphere", "radius": 1, "material": "red\u001b[2J\nx"}])"));
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK_THAT(e.message(), Contains(R"(got "red\u001b[2J\nx")"));
        CHECK(e.message().find('\x1b') == std::string::npos);
    }
    SECTION("a duplicate material name names the first") {
        const InputError e =
            parse_error(scene_text(kOneSphere, R"("materials": [{"name": "a"}, {"name": "b"},
                                                                {"name": "a"}],)"));
        CHECK(e.code() == ErrorCode::BadReference);
        CHECK(e.place() == "t.json: /materials/2/name");
        CHECK_THAT(e.message(), Contains("not used by /materials/0"));
    }
}

TEST_CASE("Numbers are checked as the float the rasterizer uses", "[formats][errors]") {
    struct Case {
        const char* name;
        std::string text;
        const char* pointer;
        const char* words;
    };
    const Case cases[] = {
        {"ortho_height 1e-50 is 0 as a float",
         scene_text(kOneSphere, R"("camera": {"ortho_height": 1e-50},)"), "/camera/ortho_height",
         "too small for a 32-bit float (it would become 0)"},
        {"fov 1e-40 is a denormal",
         scene_text(kOneSphere, R"("camera": {"fov_y_degrees": 1e-40},)"), "/camera/fov_y_degrees",
         "it would become a denormal"},
        {"fov 1e-37 overflows 1 / tan(fov / 2)",
         scene_text(kOneSphere, R"("camera": {"fov_y_degrees": 1e-37},)"), "/camera/fov_y_degrees",
         "1 / tan(fov / 2) overflows"},
        {"near 1e-50", scene_text(kOneSphere, R"("camera": {"near": 1e-50},)"), "/camera/near",
         "too small for a 32-bit float"},
        {"radius 1e-50", scene_text(R"([{"type": "sphere", "radius": 1e-50}])"),
         "/objects/0/radius", "too small for a 32-bit float"},
        {"far × near overflows", scene_text(kOneSphere, R"("camera": {"near": 10, "far": 3e38},)"),
         "/camera/far", "2 · far · near overflows"},
        {"an eye at 3.4e38 is too far, not 'up is parallel'",
         scene_text(kOneSphere, R"("camera": {"eye": [0, 3.4e38, 0], "target": [0, -3.4e38, 1]},)"),
         "/camera/eye", "too large: the distance from eye to target overflows"},
        {"version 2^64 - 1", R"({"format": "shadelab-scene", "version": 18446744073709551615})",
         "/version", "version 18446744073709551615 is newer than this build reads"},
        {"version -1", R"({"format": "shadelab-scene", "version": -1})", "/version",
         "unknown version, expected 1..1, got -1"},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const InputError e = parse_error(c.text);
        CHECK(e.place() == std::string("t.json: ") + c.pointer);
        CHECK_THAT(e.message(), Contains(c.words));
        CHECK((e.code() == ErrorCode::OutOfRange || e.code() == ErrorCode::UnsupportedVersion));
    }
    SECTION("0 itself is still fine where the range allows it") {
        const Scene s = parse(scene_text(kOneSphere, R"("background": [0, 1e-30, 0],)"));
        CHECK(s.background.y == Approx(1e-30f));
    }
}

TEST_CASE("Directions too long or too short for float arithmetic keep their direction",
          "[formats][fields]") {
    SECTION("a normal [0, 0, 3e38] is not 'a zero vector'") {
        const Scene s = parse(scene_text(R"([{"type": "triangles",
            "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
            "normals": [[0, 0, 3e38], [1e-30, 0, 0], [0, 0.5, 0.5]]}])"));
        const auto& n = s.objects[0].mesh.normals;
        REQUIRE(n.size() == 3);
        CHECK(n[0] == glm::vec3(0, 0, 1));
        CHECK(n[1] == glm::vec3(1, 0, 0));
        CHECK(n[2] == glm::vec3(0, 0.5f, 0.5f));  // ordinary ones as written
    }
    SECTION("a plane normal and a light direction") {
        const Scene s = parse(
            R"({"format": "shadelab-scene", "version": 1,
                "lights": [{"type": "directional", "direction": [0, -3e38, -3e38]}],
                "objects": [{"type": "plane", "size": 2, "normal": [0, 0, 3e38]}]})");
        CHECK(glm::normalize(s.lights[0].direction).y == Approx(-0.70711f));
        CHECK(s.objects[0].mesh.positions[0].z == 0.0f);  // a plane facing +z, through 0
    }
    SECTION("a zero vector is still an error") {
        const InputError e = parse_error(scene_text(kOneSphere, R"("camera": {"up": [0, 0, 0]},)"));
        CHECK(e.code() == ErrorCode::OutOfRange);
        CHECK(e.place() == "t.json: /camera/up");
        CHECK_THAT(e.message(), Contains("zero vector"));
    }
}

TEST_CASE("A long array of objects, and duplicate keys in it, are found in one pass",
          "[formats][fields]") {
    // 32 000 materials: parsed once, names checked through a hash table (the measurement
    // is in docs/scene-format.md; this checks the results, not the time).
    std::string materials = "[";
    for (int i = 0; i < 32000; ++i)
        materials += (i ? ",{\"name\": \"m" : "{\"name\": \"m") + std::to_string(i) + "\"}";
    SECTION("all read, the last one referable") {
        const Scene s =
            parse(scene_text(R"([{"type": "sphere", "radius": 1, "material": "m31999"}])",
                             R"("materials": )" + materials + "],"));
        CHECK(s.materials.size() == 32000);
        CHECK(s.objects[0].material == 31999);
    }
    SECTION("a duplicate key in the last one") {
        const InputError e = parse_error(
            scene_text(kOneSphere, R"("materials": )" + materials + R"(,{"n": 1, "n": 2}],)"));
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK_THAT(e.message(), Contains("duplicate key \"n\" in /materials/32000"));
    }
}
