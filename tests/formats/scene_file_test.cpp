// Scene files (visualizer/formats/scene_file.h): the shipped scenes load with the counts
// worked out by hand, every field is read, and every error kind names its code and place.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <glm/geometric.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/scene_file.h"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using shadelab::ErrorCode;
using shadelab::InputError;
using shadelab::Scene;

const std::filesystem::path kRoot(SHADELAB_SOURCE_DIR);
const std::filesystem::path kData = kRoot / "tests/formats/data";

// Counts of make_uv_sphere (geometry.h): one vertex per pole plus (S - 1) rings of s
// vertices; s triangles around each pole plus 2s per band between rings, (S - 2) bands:
//     vertices = 2 + (S - 1) s,   triangles = 2s + 2s (S - 2) = 2 s (S - 1).
constexpr std::size_t sphere_vertices(std::size_t S, std::size_t s) {
    return 2 + (S - 1) * s;
}
constexpr std::size_t sphere_triangles(std::size_t S, std::size_t s) {
    return 2 * s * (S - 1);
}
// make_quad with d divisions: a (d + 1) x (d + 1) grid of vertices, 2 triangles per cell.
constexpr std::size_t quad_vertices(std::size_t d) {
    return (d + 1) * (d + 1);
}
constexpr std::size_t quad_triangles(std::size_t d) {
    return 2 * d * d;
}

// A minimal valid scene with `objects` and `extra` top-level members spliced in.
std::string scene_text(const std::string& objects, const std::string& extra = "") {
    return R"({"format": "shadelab-scene", "version": 1, "lights": [],)" + extra +
           R"("objects": )" + objects + "}";
}
const std::string kOneSphere = R"([{"type": "sphere", "radius": 1}])";

Scene parse(const std::string& text) {
    return shadelab::formats::parse_scene(text, "t.json", kData);
}

// Parses `text`, expecting an InputError; returns it for the checks.
InputError parse_error(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError for " << text);
    throw;  // unreachable: FAIL throws
}

InputError load_error(const std::filesystem::path& file) {
    try {
        shadelab::formats::load_scene(file);
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError from " << file);
    throw;
}

}  // namespace

// --- Shipped scenes ----------------------------------------------------------------------

TEST_CASE("four_spheres.json is a plane with four spheres and one shadowing light",
          "[formats][scenes]") {
    const Scene s = shadelab::formats::load_scene(kRoot / "lessons/scenes/four_spheres.json");
    CHECK(s.name == "four spheres");
    CHECK(s.width == 800);
    CHECK(s.height == 600);
    CHECK(s.shading == shadelab::ShadingMode::Gouraud);
    REQUIRE(s.objects.size() == 5);
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].type == shadelab::LightType::Point);
    CHECK(s.lights[0].shadows);
    CHECK(s.materials.size() == 5);
    // Floor: divisions 48 -> 49 x 49 = 2401 vertices, 2 x 48² = 4608 triangles (fine enough
    // for Gouraud, which tests shadows at the vertices, to show the spheres' shadows).
    CHECK(s.objects[0].kind == shadelab::ObjectKind::Plane);
    CHECK(s.objects[0].mesh.positions.size() == quad_vertices(48));
    CHECK(s.objects[0].mesh.triangles.size() == quad_triangles(48));
    // Each ball: 24 stacks x 48 slices -> 2 + 23 x 48 = 1106 vertices, 2 x 48 x 23 = 2208
    // triangles; four of them.
    for (std::size_t i = 1; i <= 4; ++i) {
        CHECK(s.objects[i].kind == shadelab::ObjectKind::Sphere);
        CHECK(s.objects[i].mesh.positions.size() == sphere_vertices(24, 48));
        CHECK(s.objects[i].mesh.triangles.size() == sphere_triangles(24, 48));
        CHECK(s.objects[i].material == i);  // red, green, blue, yellow in order
    }
    // 4608 + 4 x 2208 = 13440 triangles; 2401 + 4 x 1106 = 6825 vertices.
    CHECK(shadelab::triangle_count(s) == 13440);
    CHECK(shadelab::vertex_count(s) == 6825);
    // The spheres rest on the plane: the lowest vertex of each is at y = 0 (centre y = r).
    for (std::size_t i = 1; i <= 4; ++i) {
        float lowest = 1e9f;
        for (glm::vec3 p : s.objects[i].mesh.positions) lowest = std::min(lowest, p.y);
        CHECK_THAT(lowest, Catch::Matchers::WithinAbs(0.0f, 1e-6));  // the south pole, exact
    }
}

TEST_CASE("single_triangle.json is one triangle with its own normals, seen orthographically",
          "[formats][scenes]") {
    const Scene s = shadelab::formats::load_scene(kRoot / "lessons/scenes/single_triangle.json");
    REQUIRE(s.objects.size() == 1);
    const shadelab::Mesh& m = s.objects[0].mesh;
    CHECK(m.positions.size() == 3);
    CHECK(m.triangles.size() == 1);
    REQUIRE(m.normals.size() == 3);
    CHECK(m.normals[2] == glm::vec3(0.0f, 0.7f, 1.0f));  // as written, not normalised
    CHECK(s.camera.projection == shadelab::Projection::Orthographic);
    CHECK(s.lights[0].type == shadelab::LightType::Directional);
    // The triangle faces the camera (+z): (p1 - p0) x (p2 - p0) has z = 1.7 * 1.4 - 0.2 * 0.9.
    const glm::vec3 n =
        glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]);
    CHECK(n.z == Approx(2.2f));
}

TEST_CASE("coarse_sphere.json is an 8 x 12 UV sphere with 168 triangles", "[formats][scenes]") {
    const Scene s = shadelab::formats::load_scene(kRoot / "lessons/scenes/coarse_sphere.json");
    REQUIRE(s.objects.size() == 1);
    // 2 + 7 x 12 = 86 vertices; 2 x 12 x 7 = 168 triangles.
    CHECK(s.objects[0].mesh.positions.size() == 86);
    CHECK(s.objects[0].mesh.triangles.size() == 168);
    CHECK(s.shading == shadelab::ShadingMode::Flat);
}

TEST_CASE("Every shipped scene loads", "[formats][scenes]") {
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kRoot / "lessons/scenes")) {
        if (entry.path().extension() != ".json") continue;
        INFO(entry.path());
        CHECK_NOTHROW(shadelab::formats::load_scene(entry.path()));
        ++count;
    }
    CHECK(count >= 3);
}

// --- Fields and defaults -----------------------------------------------------------------

TEST_CASE("Absent fields take the lecture's defaults from the headers", "[formats][fields]") {
    const Scene s = parse(scene_text(kOneSphere));
    CHECK(s.name == "t");  // the file's stem
    CHECK(s.width == 640);
    CHECK(s.height == 480);
    CHECK(s.shading == shadelab::ShadingMode::Gouraud);
    CHECK(s.normal_weighting == shadelab::NormalWeighting::Mean);
    CHECK(s.camera.fov_y_degrees == shadelab::Camera{}.fov_y_degrees);
    REQUIRE(s.materials.size() == 1);  // none given: one default material
    CHECK(s.materials[0].K_d == shadelab::Material{}.K_d);
    CHECK(s.materials[0].ambient == shadelab::AmbientMode::Fraction);
    CHECK(s.materials[0].ambient_fraction == 0.1f);  // the slide's 1/10
    CHECK_FALSE(s.materials[0].transparent);
    // Sphere defaults: 16 stacks x 32 slices -> 2 x 32 x 15 = 960 triangles.
    CHECK(s.objects[0].mesh.triangles.size() == sphere_triangles(16, 32));
    CHECK_FALSE(s.objects[0].shading.has_value());
}

TEST_CASE("Material fields: K_r models, ambient modes, transparency, grey shorthand",
          "[formats][fields]") {
    const Scene s = parse(scene_text(R"([{"type": "sphere", "radius": 1, "material": 1}])", R"(
        "materials": [
            {"name": "a", "K_d": 0.25, "K_r": [0.1, 0.2, 0.3], "n": 0},
            {"name": "b", "K_r": {"model": "schlick", "value": 0.04},
             "ambient": {"mode": "constant", "value": [0.01, 0.02, 0.03]},
             "transparency": {"K_0": 0.8, "p": 3}},
            {"name": "c", "ambient": 0.3}
        ],)"));
    REQUIRE(s.materials.size() == 3);
    const shadelab::Material& a = s.materials[0];
    CHECK(a.K_d == glm::vec3(0.25f));  // one number means grey
    CHECK(a.specular == shadelab::SpecularModel::Constant);
    CHECK(a.K_r == glm::vec3(0.1f, 0.2f, 0.3f));
    CHECK(a.n == 0.0f);
    const shadelab::Material& b = s.materials[1];
    CHECK(b.specular == shadelab::SpecularModel::Schlick);
    CHECK(b.K_r == glm::vec3(0.04f));
    CHECK(b.ambient == shadelab::AmbientMode::Constant);
    CHECK(b.ambient_constant == glm::vec3(0.01f, 0.02f, 0.03f));
    CHECK(b.transparent);
    CHECK(b.K_0 == 0.8f);
    CHECK(b.K_1 == shadelab::Material{}.K_1);  // not given: the default
    CHECK(b.p == 3.0f);
    CHECK(s.materials[2].ambient_fraction == 0.3f);
    CHECK(s.objects[0].material == 1);  // by index
}

TEST_CASE("Planes from corners or from centre, size and normal", "[formats][fields]") {
    SECTION("corners, subdivided") {
        const Scene s = parse(scene_text(R"([{"type": "plane", "divisions": 3,
            "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}])"));
        // 3 divisions: 4 x 4 = 16 vertices, 2 x 9 = 18 triangles.
        CHECK(s.objects[0].mesh.positions.size() == 16);
        CHECK(s.objects[0].mesh.triangles.size() == 18);
    }
    SECTION("centre and size: faces along the normal, default +y") {
        const Scene s =
            parse(scene_text(R"([{"type": "plane", "centre": [0, -1, 0], "size": [4, 2]},
                                            {"type": "plane", "size": 2, "normal": [0, 0, 5]}])"));
        const shadelab::Mesh& floor = s.objects[0].mesh;
        const shadelab::FaceNormal f = shadelab::face_normal(floor, 0);
        REQUIRE(f.unit.has_value());
        CHECK(f.unit->y == Approx(1.0f));
        // Width 4 along t = +x, depth 2 along b = -z: corner 0 = centre - 2t - 1b = (-2, -1, 1),
        // corner 2 = centre + 2t + 1b = (2, -1, -1). make_quad's grid stores the corners in
        // the order 0, 1, 3, 2 (row by row), so corner 2 is vertex 3.
        CHECK(floor.positions[0] == glm::vec3(-2.0f, -1.0f, 1.0f));
        CHECK(floor.positions[3] == glm::vec3(2.0f, -1.0f, -1.0f));
        const shadelab::FaceNormal wall = shadelab::face_normal(s.objects[1].mesh, 0);
        REQUIRE(wall.unit.has_value());
        CHECK(wall.unit->z == Approx(1.0f));
    }
}

TEST_CASE("OBJ objects are scaled, then translated, with paths relative to the scene",
          "[formats][fields]") {
    const Scene s = shadelab::formats::load_scene(kData / "obj_scene.json");
    REQUIRE(s.objects.size() == 1);
    const shadelab::Object& o = s.objects[0];
    CHECK(o.kind == shadelab::ObjectKind::ObjFile);
    CHECK(o.source == "tetra.obj");
    CHECK(o.mesh.triangles.size() == 4);
    // tetra.obj vertex 4 is (0, 0, 1); scale 2, translate (0, 1, 0) -> (0, 1, 2).
    CHECK(o.mesh.positions[3] == glm::vec3(0.0f, 1.0f, 2.0f));
}

TEST_CASE("Objects refer to materials by name and may override the shading mode",
          "[formats][fields]") {
    const Scene s = parse(
        scene_text(R"([{"type": "sphere", "radius": 1, "material": "shiny", "shading": "phong"}])",
                   R"("materials": [{"name": "dull"}, {"name": "shiny"}], "shading": "flat",)"));
    CHECK(s.objects[0].material == 1);
    CHECK(shadelab::shading_of(s, s.objects[0]) == shadelab::ShadingMode::Phong);
}

TEST_CASE("Degenerate triangles are not load errors", "[formats][fields]") {
    // Three collinear points: zero area. The rasterizer skips it and the trace says why.
    const Scene s = parse(scene_text(
        R"([{"type": "triangles", "vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]],
             "triangles": [[0, 1, 2]]}])"));
    CHECK(s.objects[0].mesh.triangles.size() == 1);
}

// --- Errors: code and place --------------------------------------------------------------

TEST_CASE("Each broken copy fails with its error code at its JSON pointer", "[formats][errors]") {
    struct Case {
        const char* file;
        ErrorCode code;
        const char* place;    // what() starts with the file and this pointer (or line)
        const char* message;  // and contains this
    };
    const Case cases[] = {
        {"unknown_key.json", ErrorCode::UnknownKey, "/objects/0/radios",
         "did you mean \"radius\"?"},
        {"missing_key.json", ErrorCode::MissingKey, "/objects/0/radius", "missing key"},
        {"wrong_type.json", ErrorCode::WrongType, "/image/width",
         "expected an integer in [1, 8192], got a string \"320\""},
        {"negative_radius.json", ErrorCode::OutOfRange, "/objects/0/radius",
         "expected a number > 0, got -1"},
        {"k_d_out_of_range.json", ErrorCode::OutOfRange, "/materials/0/K_d/1",
         "expected a number in [0, 1], got 1.5"},
        {"not_finite.json", ErrorCode::OutOfRange, "/objects/0/radius",
         "not finite as a 32-bit float"},
        {"bad_material.json", ErrorCode::BadReference, "/objects/0/material",
         "did you mean \"grey\"?"},
        {"image_too_large.json", ErrorCode::LimitExceeded, "/image/width", "kMaxImageSize"},
        {"newer_version.json", ErrorCode::UnsupportedVersion, "/version",
         "version 2 is newer than this build reads"},
        {"missing_obj.json", ErrorCode::MissingFile, "/objects/0/file", "models/bunny.obj"},
        {"bad_vertex_index.json", ErrorCode::BadReference, "/objects/0/triangles/1/2",
         "expected a vertex index in [0, 2], got 3"},
    };
    for (const Case& c : cases) {
        INFO(c.file);
        const InputError e = load_error(kData / c.file);
        CHECK(e.code() == c.code);
        const std::string label = (kData / c.file).string();
        CHECK_THAT(e.what(), StartsWith(label + ": " + c.place + ": "));
        CHECK_THAT(e.what(), Contains(c.message));
    }
}

TEST_CASE("A JSON syntax error names its line and column", "[formats][errors]") {
    // syntax_error.json: line 3 is `  "version": 1` without its comma; the parser stops at
    // the next token, `"name"` on line 4, column 3 (after two spaces of indent).
    const InputError e = load_error(kData / "syntax_error.json");
    CHECK(e.code() == ErrorCode::ParseError);
    CHECK(e.place() == (kData / "syntax_error.json").string() + ":4:3");
    CHECK_THAT(e.message(), StartsWith("JSON syntax error"));
}

TEST_CASE("A scene file that does not exist is a missing-file error", "[formats][errors]") {
    const InputError e = load_error(kData / "no_such_scene.json");
    CHECK(e.code() == ErrorCode::MissingFile);
    CHECK_THAT(e.what(), Contains("no_such_scene.json"));
}

TEST_CASE("An error inside a named OBJ keeps the OBJ's line and names the scene entry",
          "[formats][errors]") {
    // bad_index.obj line 9: "f 1 4 7" with 4 vertices.
    const InputError e = load_error(kData / "obj_bad_index.json");
    CHECK(e.code() == ErrorCode::BadReference);
    CHECK_THAT(e.place(), Contains("bad_index.obj:9"));
    CHECK_THAT(e.message(), Contains("obj_bad_index.json: /objects/0/file"));
}

TEST_CASE("Inline errors: each one names its code and pointer", "[formats][errors]") {
    struct Case {
        const char* name;
        std::string text;
        ErrorCode code;
        const char* pointer;
    };
    const Case cases[] = {
        {"root not an object", "[1, 2]", ErrorCode::WrongType, "(top level)"},
        {"no format", R"({"version": 1})", ErrorCode::MissingKey, "/format"},
        {"wrong format", R"({"format": "shadelab-lesson", "version": 1})",
         ErrorCode::UnsupportedVersion, "/format"},
        {"version 0", R"({"format": "shadelab-scene", "version": 0})",
         ErrorCode::UnsupportedVersion, "/version"},
        {"no lights key", R"({"format": "shadelab-scene", "version": 1, "objects": []})",
         ErrorCode::MissingKey, "/lights"},
        {"no objects", scene_text("[]"), ErrorCode::OutOfRange, "/objects"},
        {"unknown top-level key", scene_text(kOneSphere, R"("shadng": "flat",)"),
         ErrorCode::UnknownKey, "/shadng"},
        {"unknown shading", scene_text(kOneSphere, R"("shading": "goraud",)"),
         ErrorCode::OutOfRange, "/shading"},
        {"height zero", scene_text(kOneSphere, R"("image": {"height": 0},)"), ErrorCode::OutOfRange,
         "/image/height"},
        {"fractional width", scene_text(kOneSphere, R"("image": {"width": 10.5},)"),
         ErrorCode::WrongType, "/image/width"},
        {"background of 2", scene_text(kOneSphere, R"("background": [0, 0],)"),
         ErrorCode::WrongType, "/background"},
        {"fov 180", scene_text(kOneSphere, R"("camera": {"fov_y_degrees": 180},)"),
         ErrorCode::OutOfRange, "/camera/fov_y_degrees"},
        {"eye = target",
         scene_text(kOneSphere, R"("camera": {"eye": [1, 1, 1], "target": [1, 1, 1]},)"),
         ErrorCode::OutOfRange, "/camera/target"},
        {"up along view",
         scene_text(kOneSphere, R"("camera": {"eye": [0, 5, 0], "target": [0, 0, 0]},)"),
         ErrorCode::OutOfRange, "/camera/up"},
        {"far < near", scene_text(kOneSphere, R"("camera": {"near": 5, "far": 1},)"),
         ErrorCode::OutOfRange, "/camera/far"},
        {"nine lights", R"({"format": "shadelab-scene", "version": 1, "objects": [],
            "lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})",
         ErrorCode::LimitExceeded, "/lights"},
        {"direction on a point light",
         R"({"format": "shadelab-scene", "version": 1, "objects": [],
            "lights": [{"type": "point", "direction": [0, -1, 0]}]})",
         ErrorCode::UnknownKey, "/lights/0/direction"},
        {"zero direction",
         R"({"format": "shadelab-scene", "version": 1, "objects": [],
            "lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
         ErrorCode::OutOfRange, "/lights/0/direction"},
        {"negative L_p",
         R"({"format": "shadelab-scene", "version": 1, "objects": [],
            "lights": [{"L_p": [1, -1, 1]}]})",
         ErrorCode::OutOfRange, "/lights/0/L_p/1"},
        {"shadows not a bool",
         R"({"format": "shadelab-scene", "version": 1, "objects": [],
            "lights": [{"shadows": "yes"}]})",
         ErrorCode::WrongType, "/lights/0/shadows"},
        {"negative n", scene_text(kOneSphere, R"("materials": [{"n": -1}],)"),
         ErrorCode::OutOfRange, "/materials/0/n"},
        {"K_0 above 1", scene_text(kOneSphere, R"("materials": [{"transparency": {"K_0": 2}}],)"),
         ErrorCode::OutOfRange, "/materials/0/transparency/K_0"},
        {"fraction key in constant ambient",
         scene_text(kOneSphere,
                    R"("materials": [{"ambient": {"mode": "constant", "fraction": 0.1}}],)"),
         ErrorCode::UnknownKey, "/materials/0/ambient/fraction"},
        {"unknown K_r model",
         scene_text(kOneSphere, R"("materials": [{"K_r": {"model": "fresnel"}}],)"),
         ErrorCode::OutOfRange, "/materials/0/K_r/model"},
        {"duplicate material name",
         scene_text(kOneSphere, R"("materials": [{"name": "a"}, {"name": "a"}],)"),
         ErrorCode::BadReference, "/materials/1/name"},
        {"material index out of range",
         scene_text(R"([{"type": "sphere", "radius": 1, "material": 3}])"), ErrorCode::BadReference,
         "/objects/0/material"},
        {"no object type", scene_text(R"([{"radius": 1}])"), ErrorCode::MissingKey,
         "/objects/0/type"},
        {"unknown object type", scene_text(R"([{"type": "cube"}])"), ErrorCode::OutOfRange,
         "/objects/0/type"},
        {"sphere key on a plane", scene_text(R"([{"type": "plane", "size": 1, "radius": 1}])"),
         ErrorCode::UnknownKey, "/objects/0/radius"},
        {"one stack", scene_text(R"([{"type": "sphere", "radius": 1, "stacks": 1}])"),
         ErrorCode::OutOfRange, "/objects/0/stacks"},
        {"too many slices", scene_text(R"([{"type": "sphere", "radius": 1, "slices": 5000}])"),
         ErrorCode::LimitExceeded, "/objects/0/slices"},
        {"plane with corners and size", scene_text(R"([{"type": "plane", "size": 1,
                         "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}])"),
         ErrorCode::UnknownKey, "/objects/0/size"},
        {"plane with three corners",
         scene_text(R"([{"type": "plane", "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}])"),
         ErrorCode::WrongType, "/objects/0/corners"},
        {"plane without size", scene_text(R"([{"type": "plane"}])"), ErrorCode::MissingKey,
         "/objects/0/size"},
        {"huge vertex coordinate",
         scene_text(R"([{"type": "triangles", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1e39, 0]],
                         "triangles": [[0, 1, 2]]}])"),
         ErrorCode::OutOfRange, "/objects/0/vertices/2/1"},
        {"negative index",
         scene_text(R"([{"type": "triangles", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                         "triangles": [[0, -1, 2]]}])"),
         ErrorCode::BadReference, "/objects/0/triangles/0/1"},
        {"normals count",
         scene_text(R"([{"type": "triangles", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                         "triangles": [[0, 1, 2]], "normals": [[0, 0, 1]]}])"),
         ErrorCode::WrongType, "/objects/0/normals"},
        {"zero normal",
         scene_text(R"([{"type": "triangles", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                         "triangles": [[0, 1, 2]],
                         "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 1]]}])"),
         ErrorCode::OutOfRange, "/objects/0/normals/1"},
        {"negative OBJ scale", scene_text(R"([{"type": "obj", "file": "tetra.obj", "scale": -1}])"),
         ErrorCode::OutOfRange, "/objects/0/scale"},
    };
    for (const Case& c : cases) {
        INFO(c.name << ": " << c.text);
        const InputError e = parse_error(c.text);
        INFO(e.what());
        CHECK(e.code() == c.code);
        CHECK(e.place() == std::string("t.json: ") + c.pointer);
    }
}

TEST_CASE("Numbers beyond a double are a range error with line and column", "[formats][errors]") {
    // nlohmann rejects 1e400 itself (out_of_range.406) without a position; the loader finds
    // the literal: line 2, column 13 (after " \"version\": ", 12 characters).
    const InputError e = parse_error("{\"format\": \"shadelab-scene\",\n \"version\": 1e400}");
    CHECK(e.code() == ErrorCode::OutOfRange);
    CHECK(e.place() == "t.json:2:13");
}

TEST_CASE("A key given twice in one object names its line and column and the object",
          "[formats][errors]") {
    // nlohmann alone would keep the last value silently. The place is the second occurrence.
    SECTION("at the top level: \"lights\" on lines 2 and 4") {
        const InputError e = parse_error(
            "{\"format\": \"shadelab-scene\", \"version\": 1,\n"
            " \"lights\": [],\n"
            " \"objects\": [{\"type\": \"sphere\", \"radius\": 1}],\n"
            " \"lights\": []}");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == "t.json:4:2");
        CHECK(e.message() == "duplicate key \"lights\" at the top level (first at line 2)");
    }
    SECTION("in the second object: \"material\" on lines 5 and 6, after other arrays") {
        const InputError e = parse_error(
            "{\"format\": \"shadelab-scene\", \"version\": 1, \"lights\": [],\n"
            " \"materials\": [{\"name\": \"red\"}, {\"name\": \"blue\"}],\n"
            " \"objects\": [{\"type\": \"sphere\", \"radius\": 1},\n"
            "             {\"type\": \"sphere\", \"radius\": 2,\n"
            "              \"material\": \"red\",\n"
            "              \"material\": \"blue\"}]}");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == "t.json:6:15");
        CHECK(e.message() == "duplicate key \"material\" in /objects/1 (first at line 5)");
    }
    SECTION("nested in a material's transparency: \"p\" twice on one line") {
        // Column 126: 56 characters of scene_text's opening, then 69 of the materials entry.
        const InputError e = parse_error(scene_text(
            kOneSphere,
            R"("materials": [{"name": "glass", "transparency": {"p": 2, "K_0": 0.8, "p": 3}}],)"));
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == "t.json:1:126");
        CHECK(e.message() == "duplicate key \"p\" in /materials/0/transparency (first at line 1)");
    }
    SECTION("a key written with an escape is the same key") {
        const InputError e = parse_error(
            scene_text("[{\"type\": \"sphere\", \"radius\": 1,\n \"r\\u0061dius\": 2}]"));
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == "t.json:2:2");
        CHECK(e.message() == "duplicate key \"radius\" in /objects/0 (first at line 1)");
    }
    SECTION("a syntax error anywhere in the file comes first") {
        // The stray `2` on line 2, column 15, not the second "format" on line 1.
        const InputError e = parse_error(
            "{\"format\": \"shadelab-scene\", \"format\": \"shadelab-scene\",\n \"version\": 1 2}");
        CHECK(e.code() == ErrorCode::ParseError);
        CHECK(e.place() == "t.json:2:15");
        CHECK_THAT(e.message(), StartsWith("JSON syntax error"));
    }
}

TEST_CASE("The same key in sibling objects, or at different depths, is not a duplicate",
          "[formats][errors]") {
    const Scene s = parse(scene_text(
        R"([{"name": "a", "type": "sphere", "radius": 1, "material": "m"},
            {"name": "b", "type": "sphere", "radius": 2, "material": "n"}])",
        R"("name": "siblings", "materials": [{"name": "m", "transparency": {"p": 2}},
                                             {"name": "n", "transparency": {"p": 3}}],)"));
    REQUIRE(s.objects.size() == 2);
    CHECK(s.objects[1].name == "b");
    CHECK(s.objects[1].material == 1);
    CHECK(s.name == "siblings");
}

TEST_CASE("The documentation's complete example loads with every field read", "[formats][fields]") {
    const Scene s = shadelab::formats::load_scene(kData / "every_field.json");
    CHECK(s.shading == shadelab::ShadingMode::Phong);
    CHECK(s.normal_weighting == shadelab::NormalWeighting::Area);
    CHECK(s.camera.near == 0.5f);
    CHECK(s.camera.ortho_height == 6.0f);
    REQUIRE(s.lights.size() == 2);
    CHECK(s.lights[1].L_p == glm::vec3(0.3f));
    CHECK_FALSE(s.lights[1].shadows);
    REQUIRE(s.materials.size() == 3);
    CHECK(s.materials[2].transparent);
    CHECK(s.materials[2].ambient_fraction == 0.2f);
    REQUIRE(s.objects.size() == 6);
    // floor: 4 divisions -> 25 vertices, 32 triangles; wall: 4 and 2; ball 12 x 24 ->
    // 2 + 11 x 24 = 266 vertices, 2 x 24 x 11 = 528 triangles; glass ball 16 x 32 (the
    // default) -> 482 and 960; tetrahedron 4 and 4; shard 3 and 1.
    // Total: 32 + 2 + 528 + 960 + 4 + 1 = 1527 triangles.
    CHECK(s.objects[2].mesh.triangles.size() == 528);
    CHECK(s.objects[3].mesh.positions.size() == 482);
    CHECK(shadelab::triangle_count(s) == 1527);
    CHECK(s.objects[1].shading == shadelab::ShadingMode::Flat);
    // tetra.obj vertex 3 is (0, 1, 0): scale (1, 2, 1), translate (0, 0, 2.5) -> (0, 2, 2.5).
    CHECK(s.objects[4].mesh.positions[2] == glm::vec3(0.0f, 2.0f, 2.5f));
}

TEST_CASE("OBJ errors reached through a scene keep the OBJ's line", "[formats][errors]") {
    SECTION("a quad: quad.obj line 6 is \"f 1 2 3 4\"") {
        const InputError e = load_error(kData / "obj_quad.json");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK_THAT(e.place(), Contains("quad.obj:6"));
    }
    SECTION("a coordinate beyond a float: nan_vertex.obj line 4 is \"v 0 1e39 0\"") {
        const InputError e = load_error(kData / "obj_not_finite.json");
        CHECK(e.code() == ErrorCode::BadGeometry);
        CHECK_THAT(e.place(), Contains("nan_vertex.obj:4"));
    }
}
