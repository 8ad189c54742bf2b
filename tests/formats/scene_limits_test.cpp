// The scene's triangle limit (kMaxSceneTriangles) is checked from a generated object's
// parameters, before its mesh is built: the message names the object and the count.
#include <catch2/catch.hpp>

#include <string>

#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"

namespace {

shadelab::InputError parse_error(const std::string& text) {
    try {
        shadelab::formats::parse_scene(text, "t.json", ".");
    } catch (const shadelab::InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    throw;  // unreachable: FAIL throws
}

std::string scene_of(const std::string& objects) {
    return R"({"format": "shadelab-scene", "version": 1, "lights": [], "objects": [)" + objects +
           "]}";
}

}  // namespace

TEST_CASE("A sphere or plane past the triangle limit is refused from its parameters",
          "[formats][errors][limits]") {
    STATIC_REQUIRE(shadelab::formats::kMaxSceneTriangles == 4'000'000);
    // A 1024-stack, 1024-slice sphere: a fan of 1024 at each pole and 2 · 1024 per band
    // between, 2 · 1024 · 1023 = 2 095 104 triangles; two of them 4 190 208 > 4 000 000.
    const std::string big = R"({"type": "sphere", "radius": 1, "stacks": 1024, "slices": 1024})";
    const shadelab::InputError e = parse_error(scene_of(big + ", " + big));
    CHECK(e.code() == shadelab::ErrorCode::LimitExceeded);
    CHECK(e.place() == "t.json: /objects/1");
    CHECK(e.message() ==
          "limit exceeded, expected at most 4000000 triangles in the scene (kMaxSceneTriangles "
          "in shadelab/formats/scene_file.h), got 4190208 up to this object");
    // After it, a plane of 512 × 512 cells (2 · 512² = 524 288 triangles) is one too many:
    // 2 095 104 + 3 · 524 288 = 3 667 968, then 4 192 256.
    const std::string plane = R"({"type": "plane", "size": 1, "divisions": 512})";
    const shadelab::InputError p =
        parse_error(scene_of(big + ", " + plane + ", " + plane + ", " + plane + ", " + plane));
    CHECK(p.place() == "t.json: /objects/4");
    CHECK(p.message().find("got 4192256 up to this object") != std::string::npos);
}
