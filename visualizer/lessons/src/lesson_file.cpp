// Lesson files: JSON text -> Lesson, every error placed by its JSON pointer, then every step
// checked against the render of its state. The schema: docs/lesson-format.md.
//
// Index of this file
//   [SECTION] Typed readers            (the shared ones: shadelab/formats/json_reader.h)
//   [SECTION] Parameters, targets, questions
//   [SECTION] The document
//   [SECTION] States and the checks against the trace
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/json_reader.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/lessons/lesson.h"
#include "shadelab/lessons/question.h"

namespace shadelab::lessons {

namespace {

using formats::display_text;
using nlohmann::json;

// ------------------------------------------------------------------------------------------
// [SECTION] Typed readers
// ------------------------------------------------------------------------------------------

// Places, messages, typed readers and the parse: shadelab/formats/json_reader.h, shared with
// the scene loader. A lesson names its intervals by their two ends.
using formats::json_reader::child_pointer;
using formats::json_reader::Context;
using formats::json_reader::element;
using formats::json_reader::in_quotes;
using formats::json_reader::join;
using formats::json_reader::Node;
using formats::json_reader::ObjectView;
using formats::json_reader::Range;
using formats::json_reader::read_bool;
using formats::json_reader::read_enum;
using formats::json_reader::read_int;
using formats::json_reader::read_string;
using formats::json_reader::suggestion;

float read_number(const Context& ctx, const Node& n, double lo = -1e30, double hi = 1e30) {
    return formats::json_reader::read_float(ctx, n, Range{lo, hi});
}

glm::vec3 read_xyz(const Context& ctx, const Node& n, double lo = -1e6, double hi = 1e6) {
    return formats::json_reader::read_vec3(ctx, n, Range{lo, hi});
}

// [r, g, b] or one number (grey), each in [0, hi].
glm::vec3 read_rgb(const Context& ctx, const Node& n, double hi = 1.0) {
    return formats::json_reader::read_colour(ctx, n, Range{0.0, hi});
}

std::array<float, 2> read_range(const Context& ctx, const Node& n, double lo, double hi) {
    if (!n.value.is_array() || n.value.size() != 2) ctx.wrong_type(n, "an array [lo, hi]");
    const std::array<float, 2> r{read_number(ctx, element(n, 0), lo, hi),
                                 read_number(ctx, element(n, 1), lo, hi)};
    if (r[1] < r[0])
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "empty range, expected lo <= hi, got " + n.value.dump());
    return r;
}

const std::vector<std::pair<std::string, ShadingMode>> kModes = {
    {"flat", ShadingMode::Flat}, {"gouraud", ShadingMode::Gouraud}, {"phong", ShadingMode::Phong}};

Text read_text(const Context& ctx, const Node& n) {
    const ObjectView o(ctx, n, {"ja", "en"});
    Text t;
    t.ja = read_string(ctx, o.require("ja", "the Japanese text"));
    t.en = read_string(ctx, o.require("en", "the English text"));
    if (t.ja.empty() || t.en.empty())
        ctx.fail(ErrorCode::OutOfRange, n.pointer, "empty text, expected both ja and en written");
    return t;
}

// A material or light named by index or by name.
std::uint32_t read_index_or_name(const Context& ctx, const Node& n, const std::string& what,
                                 const std::vector<std::string>& names) {
    if (n.value.is_string()) {
        const std::string s = n.value.get<std::string>();
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == s) return std::uint32_t(i);
        std::vector<std::string> shown;
        for (const auto& name : names) shown.push_back(in_quotes(name));
        ctx.fail(ErrorCode::BadReference, n.pointer,
                 what + " " + in_quotes(s) + " does not exist; the scene has " + join(shown) +
                     suggestion(s, names));
    }
    const long long i = read_int(ctx, n, 0, 1 << 30);
    if (std::size_t(i) >= names.size())
        ctx.fail(ErrorCode::BadReference, n.pointer,
                 what + " " + std::to_string(i) + " does not exist; the scene has " +
                     std::to_string(names.size()));
    return std::uint32_t(i);
}

// ------------------------------------------------------------------------------------------
// [SECTION] Parameters, targets, questions
// ------------------------------------------------------------------------------------------

Parameters read_parameters(const Context& ctx, const Node& n, const Scene& scene) {
    const ObjectView o(
        ctx, n,
        {"material", "n", "K_d", "K_r", "ambient", "ambient_fraction", "ambient_constant",
         "transparent", "K_0", "K_1", "p", "light", "light_position", "L_p", "shadows"});
    Parameters p;
    std::vector<std::string> materials, lights;
    for (const Material& m : scene.materials) materials.push_back(m.name);
    for (const Light& l : scene.lights) lights.push_back(l.name);
    if (auto v = o.get("material")) p.material = read_index_or_name(ctx, *v, "material", materials);
    if (auto v = o.get("n")) p.n = read_number(ctx, *v, 0.0, 10000.0);
    if (auto v = o.get("K_d")) p.K_d = read_rgb(ctx, *v);
    if (auto v = o.get("K_r")) p.K_r = read_rgb(ctx, *v);
    if (auto v = o.get("ambient"))
        p.ambient = read_enum<AmbientMode>(
            ctx, *v, {{"fraction", AmbientMode::Fraction}, {"constant", AmbientMode::Constant}});
    if (auto v = o.get("ambient_fraction")) p.ambient_fraction = read_number(ctx, *v, 0.0, 1.0);
    if (auto v = o.get("ambient_constant")) p.ambient_constant = read_rgb(ctx, *v);
    if (auto v = o.get("transparent")) p.transparent = read_bool(ctx, *v);
    if (auto v = o.get("K_0")) p.K_0 = read_number(ctx, *v, 0.0, 1.0);
    if (auto v = o.get("K_1")) p.K_1 = read_number(ctx, *v, 0.0, 1.0);
    if (auto v = o.get("p")) p.p = read_number(ctx, *v, 0.0, 100.0);
    const bool light_change = o.has("light_position") || o.has("L_p");
    if (auto v = o.get("light")) p.light = read_index_or_name(ctx, *v, "light", lights);
    if (light_change && scene.lights.empty())
        ctx.fail(ErrorCode::BadReference, o.pointer(),
                 "changes a light, but the scene has no light");
    if (auto v = o.get("light_position")) p.light_position = read_xyz(ctx, *v);
    if (auto v = o.get("L_p")) p.L_p = read_rgb(ctx, *v, 100.0);
    if (auto v = o.get("shadows")) p.shadows = read_bool(ctx, *v);
    return p;
}

const std::vector<std::pair<std::string, Quantity>> kQuantities = {
    {"I_p", Quantity::I_p},
    {"cos_theta", Quantity::cos_theta},
    {"cos_alpha", Quantity::cos_alpha},
    {"cos_n_alpha", Quantity::cos_n_alpha},
    {"L_d", Quantity::L_d},
    {"L_r", Quantity::L_r},
    {"L_c", Quantity::L_c},
    {"K_t", Quantity::K_t},
    {"L_t", Quantity::L_t},
    {"x_a", Quantity::x_a},
    {"x_b", Quantity::x_b},
    {"I_a", Quantity::I_a},
    {"I_b", Quantity::I_b},
    {"I_vertex", Quantity::I_vertex},
    {"m", Quantity::m},
    {"N_v", Quantity::N_v},
    {"lighting_evaluations", Quantity::lighting_evaluations},
    {"model_L_d", Quantity::model_L_d},
    {"model_L_r", Quantity::model_L_r},
    {"model_L_c", Quantity::model_L_c},
    {"model_K_t", Quantity::model_K_t},
    {"model_L", Quantity::model_L},
    {"vertex_1", Quantity::vertex_1},
    {"vertex_2", Quantity::vertex_2},
    {"vertex_3", Quantity::vertex_3},
    {"transparent_end", Quantity::transparent_end},
    {"costliest_mode", Quantity::costliest_mode},
    {"in_shadow", Quantity::in_shadow},
    {"highlight", Quantity::highlight},
    {"brightest", Quantity::brightest},
};

QuestionKind kind_of(Quantity q) {
    switch (q) {
        case Quantity::vertex_1:
        case Quantity::vertex_2:
        case Quantity::vertex_3:
        case Quantity::transparent_end:
        case Quantity::costliest_mode:
        case Quantity::in_shadow:
            return QuestionKind::Choice;
        case Quantity::highlight:
        case Quantity::brightest:
            return QuestionKind::Pixel;
        default:
            return QuestionKind::Number;
    }
}

// The target a quantity is read from; nullopt: none needed.
enum class Needs { Nothing, Pixel, Scanline, Vertex, Object };
Needs needs_of(Quantity q) {
    switch (q) {
        case Quantity::I_p:
        case Quantity::cos_theta:
        case Quantity::cos_alpha:
        case Quantity::cos_n_alpha:
        case Quantity::L_d:
        case Quantity::L_r:
        case Quantity::L_c:
        case Quantity::K_t:
        case Quantity::L_t:
        case Quantity::in_shadow:
            return Needs::Pixel;
        case Quantity::x_a:
        case Quantity::x_b:
        case Quantity::I_a:
        case Quantity::I_b:
        case Quantity::vertex_1:
        case Quantity::vertex_2:
        case Quantity::vertex_3:
            return Needs::Scanline;
        case Quantity::I_vertex:
        case Quantity::m:
        case Quantity::N_v:
            return Needs::Vertex;
        default:
            return Needs::Nothing;
    }
}

std::string_view needs_words(Needs n) {
    switch (n) {
        case Needs::Pixel:
            return "a pixel target (\"pixel\": [x, y])";
        case Needs::Scanline:
            return "a scanline target (\"triangle\" and \"scanline\")";
        case Needs::Vertex:
            return "a vertex target (\"object\" and \"vertex\")";
        default:
            return "no target";
    }
}

RandomSpec read_random(const Context& ctx, const Node& n, const Scene& scene) {
    const ObjectView o(
        ctx, n,
        {"seed", "n", "K_d", "L_p", "light_position", "theta", "alpha", "beta", "triangle"});
    RandomSpec r;
    r.seed = std::uint64_t(read_int(ctx, o.require("seed", "an integer seed"), 0, 1ll << 53));
    if (auto v = o.get("n")) r.n = read_range(ctx, *v, 0.0, 1000.0);
    if (auto v = o.get("K_d")) r.K_d = read_range(ctx, *v, 0.0, 1.0);
    if (auto v = o.get("L_p")) r.L_p = read_range(ctx, *v, 0.0, 100.0);
    if (auto v = o.get("theta")) r.theta = read_range(ctx, *v, -360.0, 360.0);
    if (auto v = o.get("alpha")) r.alpha = read_range(ctx, *v, -360.0, 360.0);
    if (auto v = o.get("beta")) r.beta = read_range(ctx, *v, -360.0, 360.0);
    if (auto v = o.get("light_position")) {
        const ObjectView box(ctx, *v, {"min", "max"});
        r.light_position = std::array<glm::vec3, 2>{read_xyz(ctx, box.require("min", "[x, y, z]")),
                                                    read_xyz(ctx, box.require("max", "[x, y, z]"))};
        if (scene.lights.empty())
            ctx.fail(ErrorCode::BadReference, v->pointer, "the scene has no light to move");
    }
    if (auto v = o.get("triangle")) {
        const ObjectView t(ctx, *v, {"object", "min", "max"});
        const Node obj = t.require("object", "the object whose first triangle is redrawn");
        const long long i = read_int(ctx, obj, 0, 1 << 30);
        if (std::size_t(i) >= scene.objects.size())
            ctx.fail(ErrorCode::BadReference, obj.pointer,
                     "object " + std::to_string(i) + " does not exist; the scene has " +
                         std::to_string(scene.objects.size()));
        if (scene.objects[std::size_t(i)].mesh.triangles.empty())
            ctx.fail(ErrorCode::BadReference, obj.pointer, "the object has no triangle");
        r.triangle_object = std::uint32_t(i);
        r.triangle_box = {read_xyz(ctx, t.require("min", "[x, y, z]")),
                          read_xyz(ctx, t.require("max", "[x, y, z]"))};
    }
    return r;
}

Question read_question(const Context& ctx, const Node& n, const Scene& scene,
                       const std::optional<StepName>& target) {
    const ObjectView o(ctx, n,
                       {"kind", "prompt", "quantity", "channel", "tolerance", "object", "random",
                        "angles", "explanation"});
    Question q;
    q.kind = read_enum<QuestionKind>(ctx, o.require("kind", "\"number\", \"choice\" or \"pixel\""),
                                     {{"number", QuestionKind::Number},
                                      {"choice", QuestionKind::Choice},
                                      {"pixel", QuestionKind::Pixel}});
    q.prompt = read_text(ctx, o.require("prompt", "{\"ja\": …, \"en\": …}"));
    // The answer source: the quantity read from the render. Never a number in the file.
    const Node quantity =
        o.require("quantity",
                  "the quantity the answer is computed from (the answer is never written in "
                  "the file), e.g. \"I_p\"");
    q.quantity = read_enum<Quantity>(ctx, quantity, kQuantities);
    if (kind_of(q.quantity) != q.kind)
        ctx.fail(ErrorCode::BadReference, quantity.pointer,
                 "quantity " + in_quotes(std::string(to_string(q.quantity))) + " answers a " +
                     (kind_of(q.quantity) == QuestionKind::Number   ? "number"
                      : kind_of(q.quantity) == QuestionKind::Choice ? "choice"
                                                                    : "pixel") +
                     " question, not this kind");
    const Needs needs = needs_of(q.quantity);
    const bool ok = [&] {
        if (needs == Needs::Nothing) return true;
        if (!target) return false;
        switch (needs) {
            case Needs::Pixel:
                return target->kind == StepName::Kind::Pixel;
            case Needs::Scanline:
                return target->kind == StepName::Kind::Scanline;
            case Needs::Vertex:
                return target->kind == StepName::Kind::MeshVertex;
            default:
                return true;
        }
    }();
    if (!ok)
        ctx.fail(ErrorCode::MissingKey, quantity.pointer,
                 "no answer source: " + std::string(to_string(q.quantity)) + " is read from " +
                     std::string(needs_words(needs)) + ", and the step has " +
                     (target ? "\"" + to_string(*target) + "\"" : std::string("no target")));
    if (auto v = o.get("channel")) {
        const std::string c = read_string(ctx, *v);
        if (c.size() != 1 || std::string_view("rgbxyz").find(c[0]) == std::string_view::npos)
            ctx.fail(ErrorCode::OutOfRange, v->pointer,
                     "unknown channel, expected \"r\", \"g\", \"b\" (colours) or \"x\", \"y\", "
                     "\"z\" (N_v), got " +
                         in_quotes(c));
        q.channel = c[0];
    }
    if (q.quantity == Quantity::N_v &&
        std::string_view("xyz").find(q.channel) == std::string_view::npos)
        q.channel = 'x';
    if (q.kind == QuestionKind::Pixel) q.tolerance = 2.0f;
    if (auto v = o.get("tolerance")) q.tolerance = read_number(ctx, *v, 0.0, 1000.0);
    if (auto v = o.get("object")) {
        const long long i = read_int(ctx, *v, 0, 1 << 30);
        if (std::size_t(i) >= scene.objects.size())
            ctx.fail(ErrorCode::BadReference, v->pointer,
                     "object " + std::to_string(i) + " does not exist; the scene has " +
                         std::to_string(scene.objects.size()));
        q.object = std::uint32_t(i);
    }
    if (auto v = o.get("random")) q.random = read_random(ctx, *v, scene);
    if (auto v = o.get("angles")) {
        const ObjectView a(ctx, *v, {"theta", "alpha", "beta"});
        if (auto t = a.get("theta")) q.theta = read_number(ctx, *t, -360.0, 360.0);
        if (auto t = a.get("alpha")) q.alpha = read_number(ctx, *t, -360.0, 360.0);
        if (auto t = a.get("beta")) q.beta = read_number(ctx, *t, -360.0, 360.0);
    }
    if (auto v = o.get("explanation")) q.explanation = read_text(ctx, *v);
    return q;
}

// The target keys of a step: "pixel", or "object" with "vertex" | "triangle" [+ "scanline"].
// Checked against the scene here (the trace is checked later, once rendered).
std::optional<StepName> read_target(const Context& ctx, const ObjectView& o, const Scene& scene,
                                    std::string& pointer) {
    const auto pixel = o.get("pixel");
    const auto object = o.get("object");
    const auto vertex = o.get("vertex");
    const auto triangle = o.get("triangle");
    const auto scanline = o.get("scanline");
    if (pixel) {
        if (object || vertex || triangle || scanline)
            ctx.fail(ErrorCode::OutOfRange, pixel->pointer,
                     "a step points at one thing, expected \"pixel\" alone, or \"object\" with "
                     "\"vertex\" or \"triangle\" (and \"scanline\")");
        if (!pixel->value.is_array() || pixel->value.size() != 2)
            ctx.wrong_type(*pixel, "an array [x, y] of pixel coordinates");
        StepName n;
        n.kind = StepName::Kind::Pixel;
        n.x = int(read_int(ctx, element(*pixel, 0), 0, kMaxImageSide - 1));
        n.y = int(read_int(ctx, element(*pixel, 1), 0, kMaxImageSide - 1));
        pointer = pixel->pointer;
        return n;
    }
    if (!object && !vertex && !triangle && !scanline) return std::nullopt;
    StepName n;
    n.kind = StepName::Kind::WholeObject;
    if (object) {
        const long long i = read_int(ctx, *object, 0, 1 << 30);
        if (std::size_t(i) >= scene.objects.size())
            ctx.fail(ErrorCode::BadReference, object->pointer,
                     "object " + std::to_string(i) + " does not exist; the scene has " +
                         std::to_string(scene.objects.size()));
        n.object = std::uint32_t(i);
        pointer = object->pointer;
    } else if (scene.objects.size() != 1) {
        ctx.fail(ErrorCode::MissingKey, child_pointer(o.pointer(), "object"),
                 "missing key, expected the object (the scene has " +
                     std::to_string(scene.objects.size()) + ")");
    }
    const Mesh& mesh = scene.objects[n.object].mesh;
    if (vertex && triangle)
        ctx.fail(ErrorCode::OutOfRange, vertex->pointer,
                 "a step points at one thing, expected \"vertex\" or \"triangle\", not both");
    if (scanline && !triangle)
        ctx.fail(ErrorCode::MissingKey, child_pointer(o.pointer(), "triangle"),
                 "missing key, expected the triangle the scanline crosses");
    if (vertex) {
        const long long i = read_int(ctx, *vertex, 0, 1ll << 32);
        if (std::size_t(i) >= mesh.positions.size())
            ctx.fail(ErrorCode::BadReference, vertex->pointer,
                     "vertex " + std::to_string(i) + " does not exist; object " +
                         std::to_string(n.object) + " has " +
                         std::to_string(mesh.positions.size()));
        n.kind = StepName::Kind::MeshVertex;
        n.vertex = std::uint32_t(i);
        pointer = vertex->pointer;
    }
    if (triangle) {
        const long long i = read_int(ctx, *triangle, 0, 1ll << 32);
        if (std::size_t(i) >= mesh.triangles.size())
            ctx.fail(ErrorCode::BadReference, triangle->pointer,
                     "triangle " + std::to_string(i) + " does not exist; the scene has " +
                         std::to_string(mesh.triangles.size()) +
                         (scene.objects.size() > 1 ? " in object " + std::to_string(n.object)
                                                   : std::string()));
        n.kind = StepName::Kind::MeshTriangle;
        n.triangle = std::uint32_t(i);
        pointer = triangle->pointer;
    }
    if (scanline) {
        n.kind = StepName::Kind::Scanline;
        n.y = int(read_int(ctx, *scanline, 0, kMaxImageSide - 1));
        pointer = scanline->pointer;
    }
    return n;
}

Step read_step(const Context& ctx, const Node& n, const Scene& scene) {
    const ObjectView o(ctx, n,
                       {"title", "narration", "pixel", "object", "vertex", "triangle", "scanline",
                        "set", "shading", "show", "row", "question"});
    Step s;
    if (auto v = o.get("title")) s.title = read_text(ctx, *v);
    s.narration = read_text(ctx, o.require("narration", "{\"ja\": …, \"en\": …}"));
    s.target = read_target(ctx, o, scene, s.target_pointer);
    if (auto v = o.get("set")) s.set = read_parameters(ctx, *v, scene);
    if (auto v = o.get("shading")) s.shading = read_enum<ShadingMode>(ctx, *v, kModes);
    if (auto v = o.get("show"))
        s.show = read_enum<Show>(ctx, *v,
                                 {{"image", Show::Image},
                                  {"comparison", Show::Comparison},
                                  {"row_profile", Show::RowProfile},
                                  {"derivation", Show::Derivation},
                                  {"path_trace", Show::PathTrace}});
    if (auto v = o.get("row")) s.row = int(read_int(ctx, *v, 0, kMaxImageSide - 1));
    if (s.show == Show::RowProfile && s.row < 0)
        ctx.fail(ErrorCode::MissingKey, child_pointer(n.pointer, "row"),
                 "missing key, expected the pixel row the profile runs along");
    if (s.show == Show::Derivation && !s.target)
        ctx.fail(ErrorCode::MissingKey, child_pointer(n.pointer, "show"),
                 "a derivation needs a target, expected \"pixel\", \"vertex\" or \"scanline\"");
    if (auto v = o.get("question")) s.question = read_question(ctx, *v, scene, s.target);
    return s;
}

// ------------------------------------------------------------------------------------------
// [SECTION] The document
// ------------------------------------------------------------------------------------------

void check_version(const Context& ctx, const json& root) {
    const auto v = root.find("shadelab_lesson");
    if (v == root.end())
        ctx.fail(ErrorCode::MissingKey, "/shadelab_lesson",
                 "missing key, not a lesson file: expected \"shadelab_lesson\": " +
                     std::to_string(kLessonFormatVersion));
    if (!v->is_number_integer()) ctx.wrong_type(Node{*v, "/shadelab_lesson"}, "an integer");
    if ((v->is_number_unsigned() &&
         v->get<std::uint64_t>() > std::uint64_t(kLessonFormatVersion)) ||
        v->get<std::int64_t>() > kLessonFormatVersion)
        ctx.fail(ErrorCode::UnsupportedVersion, "/shadelab_lesson",
                 "version " + v->dump() + " is newer than this build reads, expected at most " +
                     std::to_string(kLessonFormatVersion));
    if (v->get<std::int64_t>() < 1)
        ctx.fail(ErrorCode::UnsupportedVersion, "/shadelab_lesson",
                 "unknown version, expected 1.." + std::to_string(kLessonFormatVersion) + ", got " +
                     v->dump());
}

// ------------------------------------------------------------------------------------------
// [SECTION] States and the checks against the trace
// ------------------------------------------------------------------------------------------

// Renders every step's state once (steps with the same state share a render) and resolves
// each target and question in it.
void check_against_trace(const Context& ctx, const Lesson& lesson) {
    std::vector<std::pair<std::string, std::shared_ptr<Rendered>>> cache;
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
        const Step& s = lesson.steps[k];
        const std::string at = "/steps/" + std::to_string(k);
        if (!s.target && !s.question && s.show != Show::RowProfile) continue;
        StepState state;
        try {
            state = state_at(lesson, k);
        } catch (const InputError& e) {
            ctx.fail(e.code(), at + "/set", e.message());
        }
        if (s.target) {
            Rendered r;
            try {
                r = render_state(state);
            } catch (const InputError& e) {
                ctx.fail(
                    e.code(), at,
                    "the scene cannot be drawn in this step's state: " + std::string(e.what()));
            }
            try {
                (void)find_step(r.trace, *s.target, ctx.place(s.target_pointer));
            } catch (const InputError& e) {
                throw InputError(ErrorCode::BadReference, e.place(), e.message());
            }
        }
        if (s.show == Show::RowProfile) {
            const int height = lesson.image ? (*lesson.image)[1] : state.scene.height;
            if (s.row >= height)
                ctx.fail(ErrorCode::BadReference, at + "/row",
                         "row " + std::to_string(s.row) + " does not exist; the image has " +
                             std::to_string(height) + " rows");
        }
        if (s.question) {
            try {
                (void)pose(lesson, k, 0);
            } catch (const InputError& e) {
                throw InputError(ErrorCode::BadReference, e.place(), e.message());
            }
        }
    }
}

}  // namespace

std::string in_language(const Text& t, Lang lang) {
    switch (lang) {
        case Lang::English:
            return t.en;
        case Lang::Japanese:
            return t.ja;
        case Lang::JapaneseEnglish:
            return t.ja == t.en ? t.ja : t.ja + "\n" + t.en;
    }
    return t.en;
}

std::string_view to_string(Show s) {
    switch (s) {
        case Show::Image:
            return "image";
        case Show::Comparison:
            return "comparison";
        case Show::RowProfile:
            return "row_profile";
        case Show::Derivation:
            return "derivation";
        case Show::PathTrace:
            return "path_trace";
    }
    return "image";
}

std::string_view to_string(Quantity q) {
    for (const auto& [name, value] : kQuantities)
        if (value == q) return name;
    return "?";
}

void apply(const Parameters& p, Scene& scene, RenderOptions& options, const std::string& place) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (p.material && *p.material != i) continue;
        Material& m = scene.materials[i];
        if (p.n) m.n = *p.n;
        if (p.K_d) m.K_d = *p.K_d;
        if (p.K_r) {
            m.K_r = *p.K_r;
            m.specular = SpecularModel::Constant;
        }
        if (p.ambient) m.ambient = *p.ambient;
        if (p.ambient_fraction) m.ambient_fraction = *p.ambient_fraction;
        if (p.ambient_constant) m.ambient_constant = *p.ambient_constant;
        if (p.transparent) m.transparent = *p.transparent;
        if (p.K_0) m.K_0 = *p.K_0;
        if (p.K_1) m.K_1 = *p.K_1;
        if (p.p) m.p = *p.p;
    }
    if (p.light_position || p.L_p) {
        const std::uint32_t l = p.light.value_or(0);
        if (l >= scene.lights.size())
            throw InputError(ErrorCode::BadReference, place,
                             "light " + std::to_string(l) + " does not exist; the scene has " +
                                 std::to_string(scene.lights.size()));
        if (p.light_position) {
            scene.lights[l].position = *p.light_position;
            scene.lights[l].type = LightType::Point;
        }
        if (p.L_p) scene.lights[l].L_p = *p.L_p;
    }
    if (p.shadows) options.shadows = *p.shadows;
}

StepState state_at(const Lesson& lesson, std::size_t step) {
    StepState st;
    st.scene = lesson.scene;
    st.options.shadows = lesson.shadows;
    if (lesson.shading) st.options.shading = *lesson.shading;
    if (lesson.image) {
        st.scene.width = (*lesson.image)[0];
        st.scene.height = (*lesson.image)[1];
    }
    for (std::size_t k = 0; k <= step && k < lesson.steps.size(); ++k) {
        const Step& s = lesson.steps[k];
        apply(s.set, st.scene, st.options, lesson.file + ": /steps/" + std::to_string(k) + "/set");
        if (s.shading) st.options.shading = *s.shading;
    }
    st.trace.level = lesson.trace.level;
    if (lesson.trace.region) {
        st.trace.region_x0 = (*lesson.trace.region)[0];
        st.trace.region_y0 = (*lesson.trace.region)[1];
        st.trace.region_x1 = (*lesson.trace.region)[2];
        st.trace.region_y1 = (*lesson.trace.region)[3];
    }
    if (lesson.trace.object) st.trace.object = *lesson.trace.object;
    return st;
}

Rendered render_state(const StepState& state) {
    Rendered r;
    TraceRecorder recorder(r.trace, state.trace);
    r.stats = render(state.scene, state.options, r.image, recorder);
    return r;
}

Lesson parse_lesson(std::string_view json_text, const std::string& file_label,
                    const std::filesystem::path& base_dir, bool check) {
    const Context ctx{file_label, base_dir};
    if (json_text.size() > kMaxLessonFileBytes)
        throw InputError(ErrorCode::LimitExceeded, file_label,
                         "lesson file of " + std::to_string(json_text.size()) +
                             " bytes, expected at most " + std::to_string(kMaxLessonFileBytes) +
                             " (kMaxLessonFileBytes in shadelab/lessons/lesson.h)");
    const json document = formats::json_reader::parse_json(
        json_text, file_label,
        {kMaxLessonJsonDepth, "kMaxLessonJsonDepth in shadelab/lessons/lesson.h"});
    const Node root{document, ""};
    if (!document.is_object()) ctx.wrong_type(root, "an object {\"shadelab_lesson\": 1, …}");
    check_version(ctx, document);
    const ObjectView top(ctx, root,
                         {"shadelab_lesson", "id", "section", "title", "summary", "scene",
                          "shading", "image", "shadows", "trace", "steps"});
    Lesson lesson;
    lesson.file = file_label;
    lesson.id = std::filesystem::path(file_label).stem().string();
    if (auto v = top.get("id")) lesson.id = read_string(ctx, *v);
    if (auto v = top.get("section")) lesson.section = read_string(ctx, *v);
    lesson.title = read_text(ctx, top.require("title", "{\"ja\": …, \"en\": …}"));
    if (auto v = top.get("summary")) lesson.summary = read_text(ctx, *v);

    // The scene: a path relative to the lesson, or a scene object inline.
    const Node scene = top.require("scene",
                                   "a scene file's path (relative to the lesson) or a "
                                   "scene object");
    if (scene.value.is_string()) {
        const std::string path = scene.value.get<std::string>();
        const std::filesystem::path full = base_dir / path;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(full, ec))
            ctx.fail(ErrorCode::MissingFile, scene.pointer,
                     "the scene file " + in_quotes(path) + " does not exist (looked for " +
                         in_quotes(full.lexically_normal().string()) + ")");
        lesson.scene_label = full.lexically_normal().string();
        lesson.scene = formats::load_scene(full);
    } else if (scene.value.is_object()) {
        lesson.scene_label = file_label + ": /scene";
        lesson.scene = formats::parse_scene(scene.value.dump(), lesson.scene_label, base_dir);
    } else {
        ctx.wrong_type(scene, "a path or a scene object");
    }
    if (auto v = top.get("shading")) lesson.shading = read_enum<ShadingMode>(ctx, *v, kModes);
    if (auto v = top.get("image")) {
        if (!v->value.is_array() || v->value.size() != 2)
            ctx.wrong_type(*v, "an array [width, height]");
        lesson.image = std::array<int, 2>{int(read_int(ctx, element(*v, 0), 1, 2048)),
                                          int(read_int(ctx, element(*v, 1), 1, 2048))};
    }
    if (auto v = top.get("shadows")) lesson.shadows = read_bool(ctx, *v);
    if (auto v = top.get("trace")) {
        const ObjectView t(ctx, *v, {"level", "region", "object"});
        if (auto l = t.get("level"))
            lesson.trace.level = read_enum<TraceLevel>(ctx, *l,
                                                       {{"objects", TraceLevel::Objects},
                                                        {"triangles", TraceLevel::Triangles},
                                                        {"scanlines", TraceLevel::Scanlines},
                                                        {"pixels", TraceLevel::Pixels}});
        if (auto r = t.get("region")) {
            if (!r->value.is_array() || r->value.size() != 4)
                ctx.wrong_type(*r, "an array [x0, y0, x1, y1]");
            std::array<int, 4> region{};
            for (std::size_t i = 0; i < 4; ++i)
                region[i] = int(read_int(ctx, element(*r, i), 0, kMaxImageSide));
            lesson.trace.region = region;
        }
        if (auto o = t.get("object")) {
            const long long i = read_int(ctx, *o, 0, 1 << 30);
            if (std::size_t(i) >= lesson.scene.objects.size())
                ctx.fail(ErrorCode::BadReference, o->pointer,
                         "object " + std::to_string(i) + " does not exist; the scene has " +
                             std::to_string(lesson.scene.objects.size()));
            lesson.trace.object = std::uint32_t(i);
        }
    }
    const Node steps = top.require("steps", "an array of steps");
    if (!steps.value.is_array()) ctx.wrong_type(steps, "an array of steps");
    if (steps.value.empty())
        ctx.fail(ErrorCode::OutOfRange, steps.pointer, "empty, expected at least 1 step");
    if (steps.value.size() > kMaxLessonSteps)
        ctx.fail(ErrorCode::LimitExceeded, steps.pointer,
                 "limit exceeded, expected at most " + std::to_string(kMaxLessonSteps) +
                     " steps (kMaxLessonSteps in shadelab/lessons/lesson.h)");
    for (std::size_t i = 0; i < steps.value.size(); ++i)
        lesson.steps.push_back(read_step(ctx, element(steps, i), lesson.scene));
    if (check) check_against_trace(ctx, lesson);
    return lesson;
}

Lesson load_lesson(const std::filesystem::path& file, bool check) {
    const std::string label = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(ErrorCode::MissingFile, label,
                         "cannot open the lesson file, expected an existing file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size > kMaxLessonFileBytes)
        throw InputError(ErrorCode::LimitExceeded, label,
                         "lesson file of " + std::to_string(size) + " bytes, expected at most " +
                             std::to_string(kMaxLessonFileBytes) +
                             " (kMaxLessonFileBytes in shadelab/lessons/lesson.h)");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, label, "cannot read the lesson file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse_lesson(text.str(), label, file.parent_path(), check);
}

std::vector<std::filesystem::path> list_lessons(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
        if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace shadelab::lessons
