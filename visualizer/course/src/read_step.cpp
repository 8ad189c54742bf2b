// Reading a step of a lesson file: its texts, the target it points at (checked against the
// scene; the trace is checked once rendered, lesson_check.cpp), the parameters it sets, its
// shading mode, what it shows, and its question (read_question.cpp).
#include "lesson_reader.h"
#include "shadelab/error.h"

namespace shadelab::course {

namespace {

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

}  // namespace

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

}  // namespace shadelab::course
