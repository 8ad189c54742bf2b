// Reading a step's question from a lesson file: its kind, the quantity the answer is read
// from (never a number in the file) and the target that quantity needs, the channel, the
// tolerance, the random parameters and the angles. The names of the quantities.
#include <algorithm>
#include <string_view>

#include "lesson_reader.h"
#include "shadelab/course/question.h"
#include "shadelab/error.h"

namespace shadelab::course {

namespace {

std::array<float, 2> read_range(const Context& ctx, const Node& n, double lo, double hi) {
    if (!n.value.is_array() || n.value.size() != 2) ctx.wrong_type(n, "an array [lo, hi]");
    const std::array<float, 2> r{read_number(ctx, element(n, 0), lo, hi),
                                 read_number(ctx, element(n, 1), lo, hi)};
    if (r[1] < r[0])
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "empty range, expected lo <= hi, got " + n.value.dump());
    return r;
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
    {"N_p", Quantity::N_p},
    {"x_a", Quantity::x_a},
    {"x_b", Quantity::x_b},
    {"I_a", Quantity::I_a},
    {"I_b", Quantity::I_b},
    {"N_a", Quantity::N_a},
    {"N_b", Quantity::N_b},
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
    {"concept", Quantity::conceptual},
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
        case Quantity::conceptual:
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
        case Quantity::N_p:
        case Quantity::in_shadow:
            return Needs::Pixel;
        case Quantity::x_a:
        case Quantity::x_b:
        case Quantity::I_a:
        case Quantity::I_b:
        case Quantity::N_a:
        case Quantity::N_b:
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

// The options of a conceptual question: 2 to 8, each with an id, a label, whether it is right
// and why; exactly one right; ids distinct.
std::vector<ConceptOption> read_concept_options(const Context& ctx, const Node& n) {
    if (!n.value.is_array() || n.value.size() < 2 || n.value.size() > 8)
        ctx.fail(ErrorCode::OutOfRange, n.pointer, "expected an array of 2 to 8 options");
    std::vector<ConceptOption> out;
    std::size_t right = 0;
    for (std::size_t i = 0; i < n.value.size(); ++i) {
        const Node e = element(n, i);
        const ObjectView o(ctx, e, {"id", "label", "correct", "why"});
        ConceptOption c;
        const Node id = o.require("id", "what the student types, e.g. \"a\"");
        c.id = read_string(ctx, id);
        if (c.id.empty() || c.id.find_first_of(" ,") != std::string::npos)
            ctx.fail(ErrorCode::OutOfRange, id.pointer,
                     "an id is one word, got " + in_quotes(c.id));
        for (const ConceptOption& other : out)
            if (other.id == c.id)
                ctx.fail(ErrorCode::OutOfRange, id.pointer,
                         "id " + in_quotes(c.id) + " is used twice");
        c.label = read_text(ctx, o.require("label", "{\"ja\": …, \"en\": …}"));
        if (auto v = o.get("correct")) c.correct = read_bool(ctx, *v);
        c.why =
            read_text(ctx, o.require("why", "{\"ja\": …, \"en\": …}: why it is or is not right"));
        right += c.correct ? 1 : 0;
        out.push_back(std::move(c));
    }
    if (right != 1)
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "exactly one option is right (\"correct\": true), got " + std::to_string(right));
    return out;
}

// The names of derivation lines (a question's "hidden" and "given"): the left-hand sides
// the derivations print.
std::vector<std::string> read_line_names(const Context& ctx, const Node& n) {
    static const std::vector<std::string> kNames = {
        "I_p", "I_a", "I_b",  "x_a",   "x_b",   "N_a",     "N_b",  "N_p", "z_p",
        "N_v", "N",   "I",    "L",     "L_d",   "L_r",     "L_c",  "L_t", "K_t",
        "K_r", "R",   "L_p'", "cos θ", "cos α", "cos^n α", "cos β"};
    if (!n.value.is_array())
        ctx.wrong_type(n, "an array of derivation line names, e.g. [\"I_p\", \"L\"]");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.value.size(); ++i) {
        const Node item = element(n, i);
        const std::string name = read_string(ctx, item);
        if (std::find(kNames.begin(), kNames.end(), name) == kNames.end()) {
            std::string known;
            for (const std::string& k : kNames) known += (known.empty() ? "" : ", ") + k;
            ctx.fail(ErrorCode::OutOfRange, item.pointer,
                     "unknown derivation line " + in_quotes(name) + ", expected one of " + known);
        }
        out.push_back(name);
    }
    return out;
}

}  // namespace

Question read_question(const Context& ctx, const Node& n, const Scene& scene,
                       const std::optional<StepName>& target) {
    const ObjectView o(ctx, n,
                       {"kind", "prompt", "quantity", "channel", "tolerance", "object", "random",
                        "angles", "explanation", "options", "hidden", "given"});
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
    if ((q.quantity == Quantity::N_v || q.quantity == Quantity::N_a ||
         q.quantity == Quantity::N_b || q.quantity == Quantity::N_p) &&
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
    const std::optional<Node> options = o.get("options");
    if (options && q.quantity != Quantity::conceptual)
        ctx.fail(ErrorCode::BadReference, options->pointer,
                 "only a \"concept\" question lists its options; the others are computed");
    if (q.quantity == Quantity::conceptual) {
        if (!options)
            ctx.fail(ErrorCode::MissingKey, quantity.pointer,
                     "a \"concept\" question needs \"options\": [{\"id\", \"label\", "
                     "\"correct\", \"why\"}, …]");
        q.options = read_concept_options(ctx, *options);
    }
    if (auto v = o.get("hidden")) q.hidden = read_line_names(ctx, *v);
    if (auto v = o.get("given")) {
        q.given = read_line_names(ctx, *v);
        if (q.hidden)
            for (const std::string& name : *q.given)
                if (std::find(q.hidden->begin(), q.hidden->end(), name) != q.hidden->end())
                    ctx.fail(ErrorCode::BadReference, v->pointer,
                             in_quotes(name) + " is both given and hidden");
    }
    return q;
}

std::string_view to_string(Quantity q) {
    for (const auto& [name, value] : kQuantities)
        if (value == q) return name;
    return "?";
}

}  // namespace shadelab::course
