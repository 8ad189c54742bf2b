// Scene files: JSON text -> shadelab::Scene, with every error placed by its JSON pointer.
// The schema is documented field by field in docs/scene-format.md; keep the two in step.
//
// Index of this file
//   [SECTION] Places and messages      pointers, "got ..." descriptions, nearest-key hints
//   [SECTION] Typed readers            numbers, integers, vectors, colours, strings, enums
//   [SECTION] Materials, lights, camera
//   [SECTION] Objects                  sphere, plane, obj, triangles
//   [SECTION] The document             parse, syntax errors and duplicate keys with
//                                      line:column, top level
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
#include "read_file.h"
#include "shadelab/error.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/obj_file.h"

namespace shadelab::formats {

namespace {

using nlohmann::json;

// ------------------------------------------------------------------------------------------
// [SECTION] Places and messages
// ------------------------------------------------------------------------------------------

// A value in the document and its JSON pointer (RFC 6901), e.g. "/objects/2/radius".
struct Node {
    const json& value;
    std::string pointer;
};

std::string pointer_token(std::string_view key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string child_pointer(const std::string& parent, std::string_view key) {
    return parent + "/" + pointer_token(key);
}

std::string child_pointer(const std::string& parent, std::size_t index) {
    return parent + "/" + std::to_string(index);
}

// A key or string from the document as a message shows it: quoted, control characters
// escaped, cut to kShownTextChars with "…".
std::string in_quotes(std::string_view text) {
    return "\"" + display_text(text) + "\"";
}

// A compact JSON rendering of `v` that stops once `budget` bytes are written, so a huge
// value costs no more than its first few elements (the nesting is already bounded by
// check_nesting). Returns false when it stopped early.
bool write_short(const json& v, std::string& out, std::size_t budget) {
    switch (v.type()) {
        case json::value_t::array:
        case json::value_t::object: {
            const bool object = v.is_object();
            out += object ? '{' : '[';
            bool first = true;
            for (const auto& [key, e] : v.items()) {
                if (out.size() > budget) return false;
                if (!first) out += ',';
                first = false;
                if (object) out += in_quotes(key) + ':';
                if (!write_short(e, out, budget)) return false;
            }
            out += object ? '}' : ']';
            return true;
        }
        case json::value_t::string:
            out += in_quotes(v.get_ref<const json::string_t&>());
            return true;
        default:
            out += v.dump();
            return true;
    }
}

// A value as a message echoes it: at most kShownTextChars characters, "…" when cut.
std::string shown(const json& v, bool* whole = nullptr) {
    std::string out;
    const bool complete = write_short(v, out, kShownTextChars);
    std::string text = display_text(out, kShownTextChars);
    const bool cut = !complete || text.size() != out.size();
    if (!complete && text.size() == out.size()) text += "…";
    if (whole) *whole = !cut;
    return text;
}

// "a string \"640\"", "an array [1,2]", "null": the value and its JSON type, for
// wrong-type messages.
std::string describe_typed(const json& v) {
    bool whole = false;
    switch (v.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::boolean:
            return v.get<bool>() ? "true" : "false";
        case json::value_t::string:
            return "a string " + in_quotes(v.get_ref<const json::string_t&>());
        case json::value_t::array: {
            const std::string text = shown(v, &whole);
            return whole ? "an array " + text
                         : "an array of " + std::to_string(v.size()) + " elements " + text;
        }
        case json::value_t::object: {
            const std::string text = shown(v, &whole);
            return whole ? "an object " + text
                         : "an object with " + std::to_string(v.size()) + " keys " + text;
        }
        default:
            return "a number " + v.dump();
    }
}

// Levenshtein distance, for "did you mean" on unknown keys and names.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
        }
    }
    return row[b.size()];
}

// " (did you mean \"radius\"?)" when a candidate is close, else "".
std::string suggestion(std::string_view got, const std::vector<std::string>& candidates) {
    if (got.size() > 2 * kShownTextChars) return "";  // no key or name is that long by mistake
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(2, got.size() / 3) + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(got, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return best.empty() ? "" : " (did you mean " + in_quotes(best) + "?)";
}

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
    return out;
}

// The file being read: its label for messages and the directory OBJ paths start from.
struct Context {
    std::string file;
    std::filesystem::path base_dir;

    std::string place(const std::string& pointer) const {
        return file + ": " + (pointer.empty() ? std::string("(top level)") : pointer);
    }
    [[noreturn]] void fail(ErrorCode code, const std::string& pointer,
                           const std::string& message) const {
        throw InputError(code, place(pointer), message);
    }
    [[noreturn]] void wrong_type(const Node& n, const std::string& expected) const {
        fail(ErrorCode::WrongType, n.pointer,
             "wrong type, expected " + expected + ", got " + describe_typed(n.value));
    }
};

// An object whose keys have been checked against the ones its schema allows.
class ObjectView {
public:
    ObjectView(const Context& ctx, const Node& node, std::vector<std::string> keys)
        : ctx_(ctx), node_(node), keys_(std::move(keys)) {
        if (!node.value.is_object()) ctx.wrong_type(node, "an object");
        for (const auto& [key, value] : node.value.items()) {
            if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
                ctx.fail(ErrorCode::UnknownKey, child_pointer(node.pointer, display_text(key)),
                         "unknown key, expected one of " + join(keys_) + ", got " + in_quotes(key) +
                             suggestion(key, keys_));
        }
    }

    bool has(std::string_view key) const { return node_.value.contains(key); }

    std::optional<Node> get(std::string_view key) const {
        const auto it = node_.value.find(key);
        if (it == node_.value.end()) return std::nullopt;
        return Node{*it, child_pointer(node_.pointer, key)};
    }

    Node require(std::string_view key, const std::string& expected) const {
        if (auto n = get(key)) return *n;
        ctx_.fail(ErrorCode::MissingKey, child_pointer(node_.pointer, key),
                  "missing key, expected " + expected);
    }

    const std::string& pointer() const { return node_.pointer; }

private:
    const Context& ctx_;
    const Node& node_;
    std::vector<std::string> keys_;
};

// ------------------------------------------------------------------------------------------
// [SECTION] Typed readers
// ------------------------------------------------------------------------------------------

// An allowed interval of numbers, and the words that describe it in a message.
struct Range {
    double lo = -double(FLT_MAX);
    double hi = double(FLT_MAX);
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string words() const {
        auto num = [](double v) {
            std::ostringstream s;
            s << v;
            return s.str();
        };
        const bool no_lo = lo <= -double(FLT_MAX);
        const bool no_hi = hi >= double(FLT_MAX);
        if (no_lo && no_hi) return "a finite number";
        if (no_hi) return std::string("a number ") + (lo_open ? "> " : ">= ") + num(lo);
        if (no_lo) return std::string("a number ") + (hi_open ? "< " : "<= ") + num(hi);
        return std::string("a number in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
               (hi_open ? ")" : "]");
    }
};
constexpr Range kAnyFinite{};
constexpr Range kUnit{0.0, 1.0};
constexpr Range kNonNegative{0.0, double(FLT_MAX)};
constexpr Range kPositive{0.0, double(FLT_MAX), true};

float read_float(const Context& ctx, const Node& n, const Range& range = kAnyFinite) {
    if (!n.value.is_number()) ctx.wrong_type(n, range.words());
    const double v = n.value.get<double>();
    // JSON has no NaN or inf, but 1e39 is a valid JSON number that overflows a float.
    if (!std::isfinite(v) || std::fabs(v) > double(FLT_MAX))
        ctx.fail(
            ErrorCode::OutOfRange, n.pointer,
            "not finite as a 32-bit float, expected " + range.words() + ", got " + n.value.dump());
    if (!range.contains(v))
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "out of range, expected " + range.words() + ", got " + n.value.dump());
    // The check above is made in double; the value is used as a float, where 1e-50 is 0 and
    // 1e-40 a denormal that turns into 0 or infinity in the first product (a radius of
    // 1e-50 would pass "> 0" here and fail later, in the rasterizer, without the file's
    // name).
    if (v != 0.0 && std::fabs(v) < double(FLT_MIN))
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "too small for a 32-bit float (it would become " +
                     std::string(float(v) == 0.0f ? "0" : "a denormal") + "), expected " +
                     range.words() + " that is 0 or at least 1.2e-38 in size, got " +
                     n.value.dump());
    return float(v);
}

// An integer in [lo, hi]. Above hi is a size limit (LimitExceeded) when `limit` names it,
// so the message can say which constant to raise.
int read_int(const Context& ctx, const Node& n, int lo, int hi, const char* limit = nullptr) {
    const std::string words =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n.value.is_number()) ctx.wrong_type(n, words);
    const double v = n.value.get<double>();
    if (n.value.is_number_float() && v != std::floor(v)) ctx.wrong_type(n, words);
    if (v > double(hi) && limit)
        ctx.fail(ErrorCode::LimitExceeded, n.pointer,
                 "limit exceeded, expected at most " + std::to_string(hi) + " (" + limit +
                     " in shadelab/formats/scene_file.h), got " + n.value.dump());
    if (!(v >= double(lo) && v <= double(hi)))
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "out of range, expected " + words + ", got " + n.value.dump());
    return int(v);
}

bool read_bool(const Context& ctx, const Node& n) {
    if (!n.value.is_boolean()) ctx.wrong_type(n, "true or false");
    return n.value.get<bool>();
}

std::string read_string(const Context& ctx, const Node& n, bool allow_empty = true) {
    if (!n.value.is_string()) ctx.wrong_type(n, "a string");
    std::string s = n.value.get<std::string>();
    if (!allow_empty && s.empty())
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "empty string, expected a non-empty string, got \"\"");
    return s;
}

// An array of exactly `count` elements (count == 0: any length).
void require_array(const Context& ctx, const Node& n, std::size_t count, const std::string& words) {
    if (!n.value.is_array() || (count != 0 && n.value.size() != count)) ctx.wrong_type(n, words);
}

Node element(const Node& n, std::size_t i) {
    return Node{n.value[i], child_pointer(n.pointer, i)};
}

glm::vec3 read_vec3(const Context& ctx, const Node& n, const Range& range = kAnyFinite) {
    require_array(ctx, n, 3, "an array of 3 numbers [x, y, z]");
    glm::vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[int(i)] = read_float(ctx, element(n, i), range);
    return v;
}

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

// [r, g, b], or one number for grey (r = g = b).
glm::vec3 read_colour(const Context& ctx, const Node& n, const Range& range) {
    if (n.value.is_number()) return glm::vec3(read_float(ctx, n, range));
    if (!n.value.is_array() || n.value.size() != 3)
        ctx.wrong_type(n, "an array of 3 numbers [r, g, b] or one number, each " + range.words());
    glm::vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[int(i)] = read_float(ctx, element(n, i), range);
    return v;
}

template <typename Enum>
Enum read_enum(const Context& ctx, const Node& n,
               const std::vector<std::pair<std::string, Enum>>& table) {
    std::vector<std::string> names;
    for (const auto& entry : table) names.push_back("\"" + entry.first + "\"");
    if (!n.value.is_string()) ctx.wrong_type(n, "one of " + join(names));
    const std::string s = n.value.get<std::string>();
    for (const auto& [name, value] : table)
        if (name == s) return value;
    std::vector<std::string> bare;
    for (const auto& entry : table) bare.push_back(entry.first);
    ctx.fail(ErrorCode::OutOfRange, n.pointer,
             "unknown value, expected one of " + join(names) + ", got " + in_quotes(s) +
                 suggestion(s, bare));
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
        stacks = read_int(ctx, *v, 2, kMaxSphereStacks, "kMaxSphereStacks");
    if (auto v = o.get("slices"))
        slices = read_int(ctx, *v, 3, kMaxSphereStacks, "kMaxSphereStacks");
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
        divisions = read_int(ctx, *v, 1, kMaxPlaneDivisions, "kMaxPlaneDivisions");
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

// 1-based line and column of a 0-based byte offset.
std::string line_column(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
        }
    }
    return std::to_string(line) + ":" + std::to_string(offset - line_start + 1);
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 3, column 5:
// syntax error ..."; keep the part after the position, which the place already gives.
std::string strip_nlohmann_prefix(const std::string& what) {
    const std::size_t column = what.find("column ");
    std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
    if (colon == std::string::npos) {
        const std::size_t bracket = what.find("] ");
        return bracket == std::string::npos ? what : what.substr(bracket + 2);
    }
    return what.substr(colon + 2);
}

// nlohmann reports the last character it read: the end of the offending token. Step back to
// the token's start, where a reader looks for the mistake.
std::size_t token_start(std::string_view text, std::size_t offset) {
    if (offset >= text.size()) return offset;
    auto is_word = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.';
    };
    if (text[offset] == '"') {
        for (std::size_t i = offset; i-- > 0;)
            if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) return i;
        return offset;
    }
    if (is_word(text[offset]))
        while (offset > 0 && is_word(text[offset - 1])) --offset;
    return offset;
}

// nlohmann keeps the last of two equal keys in one object, silently; a scene file that says
// "material" twice is a mistake to show, not a choice to make for the reader. A second,
// SAX pass over the (valid) text sees each key (unescaped) in document order; a stack of
// open objects and arrays gives the JSON pointer of the object being read. (nlohmann's
// callback parser would do it in one pass, but it rescans the enclosing array at the end
// of every object: quadratic in the length of an array of objects.)
class DuplicateKeyFinder {
public:
    struct Duplicate {
        std::string key;
        std::string pointer;     // of the object holding the key twice
        std::size_t first = 0;   // ordinals of the two occurrences among all the keys of the
        std::size_t second = 0;  // document, in order: key_offset() finds them in the text
    };

    // The SAX interface of nlohmann::json::sax_parse.
    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(json::number_integer_t) { return value(); }
    bool number_unsigned(json::number_unsigned_t) { return value(); }
    bool number_float(json::number_float_t, const json::string_t&) { return value(); }
    bool string(json::string_t&) { return value(); }
    bool binary(json::binary_t&) { return value(); }
    bool start_object(std::size_t) {
        open_.push_back(Open{false, {}, {}, 0});
        return true;
    }
    bool start_array(std::size_t) {
        open_.push_back(Open{true, {}, {}, 0});
        return true;
    }
    bool key(json::string_t& key) {
        Open& object = open_.back();
        object.key = key;
        const auto [it, inserted] = object.seen.emplace(key, keys_);
        if (!inserted && !found_) found_ = Duplicate{key, pointer(), it->second, keys_};
        ++keys_;
        return !found_;  // the first duplicate is the one reported: stop there
    }
    bool end_object() { return end(); }
    bool end_array() { return end(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) {
        return false;  // the text was parsed once already: it is valid JSON
    }

    const std::optional<Duplicate>& found() const { return found_; }

private:
    struct Open {
        bool is_array;
        std::unordered_map<std::string, std::size_t> seen;  // objects: each key's ordinal
        std::string key;                                    // objects: the member being read
        std::size_t index;                                  // arrays: the element being read
    };

    // A value is complete: an array moves on to its next element.
    bool value() {
        if (!open_.empty() && open_.back().is_array) ++open_.back().index;
        return true;
    }
    bool end() {
        open_.pop_back();
        return value();
    }

    // The pointer of the innermost open object: each enclosing level's current member.
    std::string pointer() const {
        std::string out;
        for (std::size_t i = 0; i + 1 < open_.size(); ++i)
            out = open_[i].is_array ? child_pointer(out, open_[i].index)
                                    : child_pointer(out, display_text(open_[i].key));
        return out;
    }

    std::vector<Open> open_;
    std::size_t keys_ = 0;
    std::optional<Duplicate> found_;
};

// nlohmann's parser is iterative, but dumping, copying and comparing a value recurse once
// per level: a document nested 100 000 deep would overflow the stack in the first message
// that describes it. So the nesting is bounded before anything else reads the text: a scan
// of the brackets outside strings, linear and allocation-free.
void check_nesting(std::string_view text, const std::string& file) {
    std::size_t depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\')
                ++i;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                throw InputError(ErrorCode::LimitExceeded, file + ":" + line_column(text, i),
                                 "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                                     " levels (kMaxJsonDepth in shadelab/formats/scene_file.h)");
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

// Byte offset of the opening quote of the `ordinal`-th key (0-based) in valid JSON text: a
// key is a string followed by ':'.
std::size_t key_offset(std::string_view text, std::size_t ordinal) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '"') continue;
        const std::size_t start = i;
        for (++i; i < text.size() && text[i] != '"'; ++i)
            if (text[i] == '\\') ++i;
        std::size_t next = i + 1;
        while (next < text.size() && std::isspace(static_cast<unsigned char>(text[next]))) ++next;
        if (next < text.size() && text[next] == ':' && ordinal-- == 0) return start;
    }
    return text.size();
}

json parse_json(std::string_view text, const std::string& file) {
    check_nesting(text, file);
    try {
        json document = json::parse(text.begin(), text.end());
        // Reported after the parse, so that a syntax error anywhere comes first.
        DuplicateKeyFinder finder;
        json::sax_parse(text.begin(), text.end(), &finder);
        if (const auto& d = finder.found()) {
            const std::size_t first = key_offset(text, d->first);
            const auto first_line = 1 + std::count(text.begin(), text.begin() + first, '\n');
            throw InputError(ErrorCode::ParseError,
                             file + ":" + line_column(text, key_offset(text, d->second)),
                             "duplicate key " + in_quotes(d->key) + " " +
                                 (d->pointer.empty() ? "at the top level" : "in " + d->pointer) +
                                 " (first at line " + std::to_string(first_line) + ")");
        }
        return document;
    } catch (const json::parse_error& e) {
        // e.byte is the 1-based index of the last character read: the offending one.
        const std::size_t offset = token_start(text, e.byte > 0 ? e.byte - 1 : 0);
        // nlohmann's text reads "syntax error while parsing object - unexpected ...".
        std::string problem = strip_nlohmann_prefix(e.what());
        if (problem.rfind("syntax error ", 0) == 0) problem = problem.substr(13);
        throw InputError(ErrorCode::ParseError, file + ":" + line_column(text, offset),
                         "JSON syntax error " + problem);
    } catch (const json::out_of_range& e) {
        // A number too large even for a double ("1e400"): nlohmann names the literal only,
        // so find it in the text for the position.
        std::string message = strip_nlohmann_prefix(e.what());
        std::string place = file;
        const std::size_t quote = message.find('\'');
        if (quote != std::string::npos) {
            const std::size_t end = message.find('\'', quote + 1);
            const std::string literal = message.substr(quote + 1, end - quote - 1);
            const std::size_t at = text.find(literal);
            if (!literal.empty() && at != std::string_view::npos)
                place += ":" + line_column(text, at);
        }
        throw InputError(ErrorCode::OutOfRange, place,
                         message + ", expected a number finite as a 32-bit float");
    } catch (const json::exception& e) {
        throw InputError(ErrorCode::ParseError, file, strip_nlohmann_prefix(e.what()));
    }
}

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
    const json document = parse_json(json_text, file_label);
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
            scene.width = read_int(ctx, *w, 1, kMaxImageSize, "kMaxImageSize");
        if (auto h = image.get("height"))
            scene.height = read_int(ctx, *h, 1, kMaxImageSize, "kMaxImageSize");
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
    const std::string text = read_whole_file(file, label, "scene", kMaxSceneFileBytes,
                                             "kMaxSceneFileBytes in shadelab/formats/scene_file.h");
    return parse_scene(text, label, file.parent_path());
}

}  // namespace shadelab::formats
