// Scene files: JSON text -> shadelab::Scene, with every error placed by its JSON pointer.
// The schema is documented field by field in docs/scene-format.md; keep the two in step.
//
// Index of this file
//   [SECTION] Typed readers            directions and enums of scenes (the shared readers,
//                                      places and messages: shadelab/formats/json_reader.h)
//   [SECTION] Materials, lights, camera
//   [SECTION] Objects                  sphere, plane, obj, triangles
//   [SECTION] The document             format and version, top level
#include "shadelab/formats/scene_file.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "direction.h"
#include "shadelab/error.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/json_reader.h"
#include "shadelab/formats/obj_file.h"
#include "shadelab/formats/read_file.h"

namespace shadelab::formats {

namespace {

// Places, messages, typed readers and the parse: shadelab/formats/json_reader.h.
using namespace json_reader;

// ------------------------------------------------------------------------------------------
// [SECTION] Typed readers
// ------------------------------------------------------------------------------------------

// A non-zero direction (light direction, plane normal, camera up, vertex normal). Only its
// direction matters, so one whose length overflows a float ([0, 0, 3e38]) or whose squares
// underflow ([1e-30, 0, 0]) is scaled by its largest component: the same direction, with a
// length float arithmetic can take (scaled_direction).
glm::vec3 read_direction(const Context& ctx, const Node& n) {
    const glm::vec3 v = read_vec3(ctx, n);
    if (v == glm::vec3(0.0f))
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "zero vector, expected a non-zero direction, got " + shown(n.value));
    return scaled_direction(v);
}

const std::vector<std::pair<std::string, ShadingMode>> kShadingModes = {
    {"flat", ShadingMode::Flat}, {"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}};

// ------------------------------------------------------------------------------------------
// [SECTION] Materials, lights, camera
// ------------------------------------------------------------------------------------------

// K_r: a number or [r, g, b] (a constant), or {"model": "constant" | "schlick", "value": ...}.
void read_specular(const Context& ctx, const Node& n, Material& m) {
    if (n.value.is_number() || n.value.is_array()) {
        m.specular = SpecularModel::Constant;
        m.K_r = read_colour(ctx, n, kUnit);
        return;
    }
    if (!n.value.is_object())
        ctx.wrong_type(n, "a number, [r, g, b], or an object {\"model\", \"value\"}");
    const ObjectView o(ctx, n, {"model", "value"});
    if (auto model = o.get("model"))
        m.specular = read_enum<SpecularModel>(
            ctx, *model,
            {{"constant", SpecularModel::Constant}, {"schlick", SpecularModel::Schlick}});
    if (auto value = o.get("value")) m.K_r = read_colour(ctx, *value, kUnit);
}

// ambient: a number (the fraction), or {"mode": "fraction", "fraction": f} or
// {"mode": "constant", "value": [r, g, b]}.
void read_ambient(const Context& ctx, const Node& n, Material& m) {
    if (n.value.is_number()) {
        m.ambient = AmbientMode::Fraction;
        m.ambient_fraction = read_float(ctx, n, kUnit);
        return;
    }
    if (!n.value.is_object())
        ctx.wrong_type(n, "a number (the fraction) or an object {\"mode\", ...}");
    // The mode decides which of the other keys belongs, so read it before checking keys.
    AmbientMode mode = AmbientMode::Fraction;
    if (auto it = n.value.find("mode"); it != n.value.end())
        mode = read_enum<AmbientMode>(
            ctx, Node{*it, child_pointer(n.pointer, "mode")},
            {{"fraction", AmbientMode::Fraction}, {"constant", AmbientMode::Constant}});
    m.ambient = mode;
    if (mode == AmbientMode::Fraction) {
        const ObjectView o(ctx, n, {"mode", "fraction"});
        if (auto f = o.get("fraction")) m.ambient_fraction = read_float(ctx, *f, kUnit);
    } else {
        const ObjectView o(ctx, n, {"mode", "value"});
        m.ambient_constant = read_colour(ctx, o.require("value", "[r, g, b] in [0, 1]"), kUnit);
    }
}

Material read_material(const Context& ctx, const Node& n, std::size_t index) {
    const ObjectView o(ctx, n, {"name", "K_d", "K_r", "n", "ambient", "transparency"});
    Material m;  // the lecture's defaults (lighting.h)
    m.name = "material" + std::to_string(index);
    if (auto v = o.get("name")) m.name = read_string(ctx, *v, false);
    if (auto v = o.get("K_d")) m.K_d = read_colour(ctx, *v, kUnit);
    if (auto v = o.get("K_r")) read_specular(ctx, *v, m);
    if (auto v = o.get("n")) m.n = read_float(ctx, *v, kNonNegative);
    if (auto v = o.get("ambient")) read_ambient(ctx, *v, m);
    if (auto v = o.get("transparency")) {
        // Presence makes the material transparent; K_0, K_1, p default to lighting.h's.
        const ObjectView t(ctx, *v, {"K_0", "K_1", "p"});
        m.transparent = true;
        if (auto k = t.get("K_0")) m.K_0 = read_float(ctx, *k, kUnit);
        if (auto k = t.get("K_1")) m.K_1 = read_float(ctx, *k, kUnit);
        if (auto k = t.get("p")) m.p = read_float(ctx, *k, kNonNegative);
    }
    return m;
}

Light read_light(const Context& ctx, const Node& n, std::size_t index) {
    if (!n.value.is_object()) ctx.wrong_type(n, "an object");
    Light light;  // scene.h's defaults
    light.name = "light" + std::to_string(index);
    if (auto it = n.value.find("type"); it != n.value.end())
        light.type = read_enum<LightType>(
            ctx, Node{*it, child_pointer(n.pointer, "type")},
            {{"point", LightType::Point}, {"directional", LightType::Directional}});
    // A point light has a position, a directional light a direction; not both.
    const bool point = light.type == LightType::Point;
    const ObjectView o(ctx, n,
                       {"name", "type", point ? "position" : "direction", "L_p", "shadows"});
    if (auto v = o.get("name")) light.name = read_string(ctx, *v, false);
    if (auto v = o.get("position")) light.position = read_vec3(ctx, *v);
    if (auto v = o.get("direction")) light.direction = read_direction(ctx, *v);
    if (auto v = o.get("L_p")) light.L_p = read_colour(ctx, *v, kNonNegative);
    if (auto v = o.get("shadows")) light.shadows = read_bool(ctx, *v);
    return light;
}

Camera read_camera(const Context& ctx, const Node& n) {
    const ObjectView o(
        ctx, n,
        {"projection", "eye", "target", "up", "fov_y_degrees", "ortho_height", "near", "far"});
    Camera c;  // scene.h's defaults
    if (auto v = o.get("projection"))
        c.projection = read_enum<Projection>(
            ctx, *v,
            {{"perspective", Projection::Perspective}, {"orthographic", Projection::Orthographic}});
    if (auto v = o.get("eye")) c.eye = read_vec3(ctx, *v);
    if (auto v = o.get("target")) c.target = read_vec3(ctx, *v);
    if (auto v = o.get("up")) c.up = read_direction(ctx, *v);
    if (auto v = o.get("fov_y_degrees"))
        c.fov_y_degrees = read_float(ctx, *v, {0.0, 180.0, true, true});
    if (auto v = o.get("ortho_height")) c.ortho_height = read_float(ctx, *v, kPositive);
    if (auto v = o.get("near")) c.near = read_float(ctx, *v, kPositive);
    if (auto v = o.get("far")) c.far = read_float(ctx, *v, kPositive);

    // The view frame must exist: eye != target, and up not along the view direction. The
    // rasterizer works in float: |target - eye| must not overflow (an eye at 3.4e38 is not
    // "up is parallel", it is too far).
    const glm::vec3 view = c.target - c.eye;
    if (c.target == c.eye)
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "target"),
                 "target equals eye, expected a point different from the eye");
    if (!std::isfinite(glm::length(view)) ||
        !std::isfinite(1e-6f * glm::length(view) * glm::length(c.up)))
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "eye"),
                 "too large: the distance from eye to target overflows a 32-bit float, expected "
                 "eye and target closer together (each coordinate well below 1e38)");
    if (!(glm::length(view) > 1e-18f))
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "target"),
                 "too close to the eye for 32-bit float arithmetic, expected a distance of at "
                 "least 1e-18");
    const float sine = glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up)));
    if (!(sine > 1e-4f))
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "up"),
                 "up is parallel to the view direction, expected a vector not parallel to "
                 "target - eye");
    // The projection divides by tan(fov / 2) and multiplies far by near: both must stay
    // finite as floats, or the first render fails without naming the file.
    if (auto v = o.get("fov_y_degrees");
        v && !std::isfinite(1.0f / std::tan(glm::radians(c.fov_y_degrees) / 2.0f)))
        ctx.fail(ErrorCode::OutOfRange, v->pointer,
                 "too small: 1 / tan(fov / 2) overflows a 32-bit float, expected a number in (0, "
                 "180) of at least 1e-36, got " +
                     v->value.dump());
    if (!std::isfinite(2.0f * c.far * c.near))
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "far"),
                 "too large: 2 · far · near overflows a 32-bit float, expected far · near below "
                 "1e38");
    if (!(c.far > c.near)) {
        std::ostringstream s;
        s << "out of range, expected a number > near (" << c.near << "), got " << c.far;
        ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, "far"), s.str());
    }
    return c;
}

// ------------------------------------------------------------------------------------------
// [SECTION] Objects
// ------------------------------------------------------------------------------------------

const std::vector<std::string> kCommonObjectKeys = {"name", "type", "material", "shading"};

std::vector<std::string> object_keys(std::initializer_list<std::string> specific) {
    std::vector<std::string> keys = kCommonObjectKeys;
    keys.insert(keys.end(), specific);
    return keys;
}

// The scene's triangle limit, checked from a generated object's parameters before its mesh
// is built (a 1024 × 1024 sphere is two million triangles: slow to make, slower under the
// sanitizers), with the message the check after each object gives.
void check_triangle_budget(const Context& ctx, const Node& n, std::size_t before,
                           std::size_t count) {
    if (before + count > kMaxSceneTriangles)
        ctx.fail(ErrorCode::LimitExceeded, n.pointer,
                 "limit exceeded, expected at most " + std::to_string(kMaxSceneTriangles) +
                     " triangles in the scene (kMaxSceneTriangles in "
                     "shadelab/formats/scene_file.h), got " +
                     std::to_string(before + count) + " up to this object");
}

Mesh read_sphere(const Context& ctx, const Node& n, std::size_t before) {
    const ObjectView o(ctx, n, object_keys({"centre", "radius", "stacks", "slices"}));
    glm::vec3 centre(0.0f);
    if (auto v = o.get("centre")) centre = read_vec3(ctx, *v);
    const float radius = read_float(ctx, o.require("radius", "a number > 0"), kPositive);
    int stacks = 16;
    int slices = 32;
    if (auto v = o.get("stacks"))
        stacks = read_int(ctx, *v, 2, kMaxSphereStacks,
                          "kMaxSphereStacks in shadelab/formats/scene_file.h");
    if (auto v = o.get("slices"))
        slices = read_int(ctx, *v, 3, kMaxSphereStacks,
                          "kMaxSphereStacks in shadelab/formats/scene_file.h");
    // make_uv_sphere: a fan of `slices` at each pole and 2 · slices per band between.
    check_triangle_budget(ctx, n, before, 2 * std::size_t(slices) * std::size_t(stacks - 1));
    return make_uv_sphere(centre, radius, stacks, slices);
}

// Two ways to give a plane: four corners counter-clockwise seen from the front, or a
// centre, a size [width, depth] and a normal. For the second, the edges run along
//     t = normalize(h × normal),  b = normal × t,  h = −z (or +y when normal is near ±z)
// so that t × b = normal: for the default normal +y, width runs along +x and depth along z.
Mesh read_plane(const Context& ctx, const Node& n, std::size_t before) {
    const ObjectView o(ctx, n, object_keys({"corners", "centre", "size", "normal", "divisions"}));
    int divisions = 1;
    if (auto v = o.get("divisions"))
        divisions = read_int(ctx, *v, 1, kMaxPlaneDivisions,
                             "kMaxPlaneDivisions in shadelab/formats/scene_file.h");
    // make_quad: two triangles per cell.
    check_triangle_budget(ctx, n, before, 2 * std::size_t(divisions) * std::size_t(divisions));
    std::array<glm::vec3, 4> corners;
    if (auto c = o.get("corners")) {
        for (const char* key : {"centre", "size", "normal"})
            if (o.has(key))
                ctx.fail(ErrorCode::UnknownKey, child_pointer(o.pointer(), key),
                         "conflicting keys, expected either \"corners\" or \"centre\"/\"size\"/"
                         "\"normal\", got both \"corners\" and \"" +
                             std::string(key) + "\"");
        require_array(ctx, *c, 4, "an array of 4 points [[x, y, z], ...] counter-clockwise");
        for (std::size_t i = 0; i < 4; ++i) corners[i] = read_vec3(ctx, element(*c, i));
        return make_quad(corners, divisions);
    }
    glm::vec3 centre(0.0f);
    glm::vec3 normal(0.0f, 1.0f, 0.0f);
    if (auto v = o.get("centre")) centre = read_vec3(ctx, *v);
    if (auto v = o.get("normal")) normal = glm::normalize(read_direction(ctx, *v));
    const Node size_node = o.require("size", "\"size\" [width, depth] (or \"corners\")");
    glm::vec2 size;
    if (size_node.value.is_number()) {
        size = glm::vec2(read_float(ctx, size_node, kPositive));
    } else {
        require_array(ctx, size_node, 2, "a number > 0 or [width, depth]");
        size = {read_float(ctx, element(size_node, 0), kPositive),
                read_float(ctx, element(size_node, 1), kPositive)};
    }
    const glm::vec3 h = std::fabs(normal.z) < 0.9f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    const glm::vec3 t = glm::normalize(glm::cross(h, normal));
    const glm::vec3 b = glm::cross(normal, t);
    const glm::vec3 u = t * (size.x / 2.0f);
    const glm::vec3 w = b * (size.y / 2.0f);
    corners = {centre - u - w, centre + u - w, centre + u + w, centre - u + w};
    return make_quad(corners, divisions);
}

Mesh read_obj_object(const Context& ctx, const Node& n, std::string& source) {
    const ObjectView o(ctx, n, object_keys({"file", "translate", "scale"}));
    const Node file_node = o.require("file", "a path to an OBJ file (relative to the scene)");
    source = read_string(ctx, file_node, false);
    glm::vec3 translate(0.0f);
    glm::vec3 scale(1.0f);
    if (auto v = o.get("translate")) translate = read_vec3(ctx, *v);
    if (auto v = o.get("scale")) scale = read_colour(ctx, *v, kPositive);  // number or [x, y, z]

    std::filesystem::path path(source);
    if (path.is_relative()) path = (ctx.base_dir / path).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        ctx.fail(
            ErrorCode::MissingFile, file_node.pointer,
            "missing file, expected an OBJ file at " + path.string() + ", got \"" + source + "\"");
    Mesh mesh;
    try {
        mesh = load_obj(path);
    } catch (const InputError& e) {
        // Keep the OBJ's own place (file:line) and say which scene entry named it.
        throw InputError(e.code(), e.place(),
                         e.message() + " (named by " + ctx.place(file_node.pointer) + ")");
    }
    // p' = scale * p + translate; normals transform with the inverse scale (scale > 0).
    for (glm::vec3& p : mesh.positions) p = scale * p + translate;
    for (glm::vec3& normal : mesh.normals) normal = scaled_direction(normal / scale);
    return mesh;
}

Mesh read_triangles(const Context& ctx, const Node& n) {
    const ObjectView o(ctx, n, object_keys({"vertices", "triangles", "normals"}));
    Mesh mesh;
    const Node vertices = o.require("vertices", "an array of points [[x, y, z], ...]");
    require_array(ctx, vertices, 0, "an array of points [[x, y, z], ...]");
    if (vertices.value.empty())
        ctx.fail(ErrorCode::OutOfRange, vertices.pointer,
                 "empty, expected at least 3 vertices, got []");
    if (vertices.value.size() > kMaxSceneTriangles * 3)
        ctx.fail(ErrorCode::LimitExceeded, vertices.pointer,
                 "limit exceeded, expected at most " + std::to_string(kMaxSceneTriangles * 3) +
                     " vertices, got " + std::to_string(vertices.value.size()));
    for (std::size_t i = 0; i < vertices.value.size(); ++i)
        mesh.positions.push_back(read_vec3(ctx, element(vertices, i)));

    const Node triangles = o.require("triangles", "an array of index triples [[i, j, k], ...]");
    require_array(ctx, triangles, 0, "an array of index triples [[i, j, k], ...]");
    if (triangles.value.empty())
        ctx.fail(ErrorCode::OutOfRange, triangles.pointer,
                 "empty, expected at least 1 triangle, got []");
    const int last = int(std::min<std::size_t>(mesh.positions.size(), 1u << 30)) - 1;
    for (std::size_t t = 0; t < triangles.value.size(); ++t) {
        const Node tri = element(triangles, t);
        require_array(ctx, tri, 3, "an array of 3 vertex indices [i, j, k]");
        Triangle indices{};
        for (std::size_t k = 0; k < 3; ++k) {
            const Node index = element(tri, k);
            if (!index.value.is_number_integer())
                ctx.wrong_type(index, "a vertex index (an integer)");
            const auto value = index.value.get<std::int64_t>();
            if (value < 0 || value > last)
                ctx.fail(ErrorCode::BadReference, index.pointer,
                         "bad reference, expected a vertex index in [0, " + std::to_string(last) +
                             "], got " + index.value.dump());
            indices[k] = std::uint32_t(value);
        }
        mesh.triangles.push_back(indices);
    }

    if (auto normals = o.get("normals")) {
        const std::string words = "an array of " + std::to_string(mesh.positions.size()) +
                                  " normals [[x, y, z], ...], one per vertex";
        require_array(ctx, *normals, mesh.positions.size(), words);
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.normals.push_back(read_direction(ctx, element(*normals, i)));
    }
    return mesh;
}

// The scene's materials and their names, looked up in constant time (a scene may hold many).
struct MaterialTable {
    const std::vector<Material>& list;
    std::unordered_map<std::string, std::uint32_t> by_name;
};

// "the name of a material ("red", "green", … 20000 names) or an index in [0, 19999]": at
// most 8 names are listed.
std::string material_words(const std::vector<Material>& materials) {
    constexpr std::size_t kListed = 8;
    std::string names;
    for (std::size_t i = 0; i < materials.size() && i < kListed; ++i)
        names += (i ? ", " : "") + in_quotes(materials[i].name);
    if (materials.size() > kListed) names += ", … " + std::to_string(materials.size()) + " names";
    return "the name of a material (" + names + ") or an index in [0, " +
           std::to_string(materials.size() - 1) + "]";
}

// "material": a name from /materials, or an index into it.
std::uint32_t read_material_ref(const Context& ctx, const Node& n, const MaterialTable& table) {
    const std::vector<Material>& materials = table.list;
    if (n.value.is_string()) {
        const std::string& name = n.value.get_ref<const json::string_t&>();
        if (const auto it = table.by_name.find(name); it != table.by_name.end()) return it->second;
        std::vector<std::string> names;
        for (const Material& m : materials) names.push_back(m.name);
        ctx.fail(ErrorCode::BadReference, n.pointer,
                 "bad reference, expected " + material_words(materials) + ", got " +
                     in_quotes(name) + suggestion(name, names));
    }
    if (!n.value.is_number_integer()) ctx.wrong_type(n, material_words(materials));
    const bool negative = n.value.is_number_integer() && !n.value.is_number_unsigned() &&
                          n.value.get<std::int64_t>() < 0;
    const auto index = negative ? 0 : n.value.get<std::uint64_t>();
    if (negative || index >= materials.size())
        ctx.fail(
            ErrorCode::BadReference, n.pointer,
            "bad reference, expected " + material_words(materials) + ", got " + n.value.dump());
    return std::uint32_t(index);
}

// `before`: the triangles of the objects before this one.
Object read_object(const Context& ctx, const Node& n, std::size_t index,
                   const MaterialTable& materials, std::size_t before) {
    if (!n.value.is_object()) ctx.wrong_type(n, "an object");
    Object object;
    object.name = "object" + std::to_string(index);
    // The type decides which keys are allowed, so read it first.
    const auto type_it = n.value.find("type");
    if (type_it == n.value.end())
        ctx.fail(ErrorCode::MissingKey, child_pointer(n.pointer, "type"),
                 "missing key, expected one of \"sphere\", \"plane\", \"obj\", \"triangles\"");
    object.kind = read_enum<ObjectKind>(ctx, Node{*type_it, child_pointer(n.pointer, "type")},
                                        {{"sphere", ObjectKind::Sphere},
                                         {"plane", ObjectKind::Plane},
                                         {"obj", ObjectKind::ObjFile},
                                         {"triangles", ObjectKind::Triangles}});
    switch (object.kind) {
        case ObjectKind::Sphere:
            object.mesh = read_sphere(ctx, n, before);
            break;
        case ObjectKind::Plane:
            object.mesh = read_plane(ctx, n, before);
            break;
        case ObjectKind::ObjFile:
            object.mesh = read_obj_object(ctx, n, object.source);
            break;
        case ObjectKind::Triangles:
            object.mesh = read_triangles(ctx, n);
            break;
    }
    // The keys were checked by the type's reader; the common ones are read here.
    if (auto it = n.value.find("name"); it != n.value.end())
        object.name = read_string(ctx, Node{*it, child_pointer(n.pointer, "name")}, false);
    if (auto it = n.value.find("material"); it != n.value.end())
        object.material =
            read_material_ref(ctx, Node{*it, child_pointer(n.pointer, "material")}, materials);
    if (auto it = n.value.find("shading"); it != n.value.end())
        object.shading = read_enum<ShadingMode>(ctx, Node{*it, child_pointer(n.pointer, "shading")},
                                                kShadingModes);
    // The loaders above check as they go; this is the shared last word on the mesh.
    validate_mesh(object.mesh, ctx.place(n.pointer));
    return object;
}

// ------------------------------------------------------------------------------------------
// [SECTION] The document
// ------------------------------------------------------------------------------------------

// The format tag and version come first, so that a lesson or trace file given by mistake
// reads "not a scene file" rather than a list of unknown keys.
void check_format(const Context& ctx, const Node& root) {
    const auto format = root.value.find("format");
    if (format == root.value.end())
        ctx.fail(ErrorCode::MissingKey, "/format", "missing key, expected \"shadelab-scene\"");
    if (!format->is_string() || format->get<std::string>() != "shadelab-scene")
        ctx.fail(ErrorCode::UnsupportedVersion, "/format",
                 "not a scene file, expected \"shadelab-scene\", got " + shown(*format));
    const auto version = root.value.find("version");
    if (version == root.value.end())
        ctx.fail(ErrorCode::MissingKey, "/version",
                 "missing key, expected " + std::to_string(kSceneFormatVersion));
    if (!version->is_number_integer()) ctx.wrong_type(Node{*version, "/version"}, "an integer");
    // An unsigned number above INT64_MAX (2^64 - 1) is newer too, and printed as written.
    if (version->is_number_unsigned() && version->get<std::uint64_t>() > kSceneFormatVersion)
        ctx.fail(ErrorCode::UnsupportedVersion, "/version",
                 "version " + version->dump() + " is newer than this build reads, expected " +
                     "at most " + std::to_string(kSceneFormatVersion));
    const auto v = version->get<std::int64_t>();
    if (v < 1)
        ctx.fail(ErrorCode::UnsupportedVersion, "/version",
                 "unknown version, expected 1.." + std::to_string(kSceneFormatVersion) + ", got " +
                     std::to_string(v));
}

}  // namespace

Scene parse_scene(std::string_view json_text, const std::string& file_label,
                  const std::filesystem::path& base_dir) {
    const Context ctx{file_label, base_dir};
    if (json_text.size() > kMaxSceneFileBytes)
        throw InputError(ErrorCode::LimitExceeded, file_label,
                         "scene file of " + std::to_string(json_text.size()) +
                             " bytes, expected at most " + std::to_string(kMaxSceneFileBytes) +
                             " (kMaxSceneFileBytes in shadelab/formats/scene_file.h)");
    const json document = parse_json(
        json_text, file_label, {kMaxJsonDepth, "kMaxJsonDepth in shadelab/formats/scene_file.h"});
    const Node root{document, ""};
    if (!document.is_object())
        ctx.wrong_type(root, "an object {\"format\": \"shadelab-scene\", ...}");
    check_format(ctx, root);
    const ObjectView top(
        ctx, root,
        {"format", "version", "name", "description", "image", "background", "shading",
         "normal_weighting", "camera", "lights", "materials", "objects"});

    Scene scene;
    // 1. Name, image, background, shading.
    scene.name = std::filesystem::path(file_label).stem().string();
    if (auto v = top.get("name")) scene.name = read_string(ctx, *v);
    if (auto v = top.get("description")) read_string(ctx, *v);  // for readers of the file only
    if (auto v = top.get("image")) {
        const ObjectView image(ctx, *v, {"width", "height"});
        if (auto w = image.get("width"))
            scene.width = read_int(ctx, *w, 1, kMaxImageSize,
                                   "kMaxImageSize in shadelab/formats/scene_file.h");
        if (auto h = image.get("height"))
            scene.height = read_int(ctx, *h, 1, kMaxImageSize,
                                    "kMaxImageSize in shadelab/formats/scene_file.h");
    }
    if (auto v = top.get("background")) scene.background = read_colour(ctx, *v, kUnit);
    if (auto v = top.get("shading")) scene.shading = read_enum<ShadingMode>(ctx, *v, kShadingModes);
    if (auto v = top.get("normal_weighting"))
        scene.normal_weighting = read_enum<NormalWeighting>(ctx, *v,
                                                            {{"mean", NormalWeighting::Mean},
                                                             {"area", NormalWeighting::Area},
                                                             {"angle", NormalWeighting::Angle}});
    if (auto v = top.get("camera")) scene.camera = read_camera(ctx, *v);

    // 2. Materials before objects, which refer to them. None given: one default material.
    MaterialTable materials{scene.materials, {}};
    if (auto v = top.get("materials")) {
        require_array(ctx, *v, 0, "an array of materials");
        for (std::size_t i = 0; i < v->value.size(); ++i) {
            const Node m = element(*v, i);
            scene.materials.push_back(read_material(ctx, m, i));
            const auto [it, inserted] =
                materials.by_name.emplace(scene.materials.back().name, std::uint32_t(i));
            if (!inserted)
                ctx.fail(ErrorCode::BadReference, child_pointer(m.pointer, "name"),
                         "duplicate material name, expected a name not used by " +
                             child_pointer(v->pointer, it->second) + ", got " +
                             in_quotes(scene.materials.back().name));
        }
    }
    if (scene.materials.empty()) {
        scene.materials.push_back(Material{});
        materials.by_name.emplace(scene.materials.back().name, 0);
    }

    // 3. Lights: required, so that a scene without light is a decision ([]), not an accident.
    const Node lights = top.require("lights", "an array of lights (may be empty: [])");
    require_array(ctx, lights, 0, "an array of lights");
    if (lights.value.size() > kMaxLights)
        ctx.fail(ErrorCode::LimitExceeded, lights.pointer,
                 "limit exceeded, expected at most " + std::to_string(kMaxLights) +
                     " lights (kMaxLights in shadelab/lighting.h), got " +
                     std::to_string(lights.value.size()));
    for (std::size_t i = 0; i < lights.value.size(); ++i)
        scene.lights.push_back(read_light(ctx, element(lights, i), i));

    // 4. Objects, with a limit on the scene's total triangle count.
    const Node objects = top.require("objects", "an array of objects");
    require_array(ctx, objects, 0, "an array of objects");
    if (objects.value.empty())
        ctx.fail(ErrorCode::OutOfRange, objects.pointer,
                 "empty, expected at least 1 object, got []");
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < objects.value.size(); ++i) {
        const Node o = element(objects, i);
        scene.objects.push_back(read_object(ctx, o, i, materials, triangles));
        triangles += scene.objects.back().mesh.triangles.size();
        if (triangles > kMaxSceneTriangles)
            ctx.fail(ErrorCode::LimitExceeded, o.pointer,
                     "limit exceeded, expected at most " + std::to_string(kMaxSceneTriangles) +
                         " triangles in the scene (kMaxSceneTriangles in "
                         "shadelab/formats/scene_file.h), got " +
                         std::to_string(triangles) + " up to this object");
    }
    return scene;
}

Scene load_scene(const std::filesystem::path& file) {
    const std::string label = file.string();
    const std::string text = read_whole_file(
        file, label,
        {"scene", kMaxSceneFileBytes, "kMaxSceneFileBytes in shadelab/formats/scene_file.h"});
    return parse_scene(text, label, file.parent_path());
}

}  // namespace shadelab::formats
