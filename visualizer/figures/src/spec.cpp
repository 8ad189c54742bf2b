// Figure specs: JSON files naming figures as data (docs/figures.md), so a course keeps its
// figures beside its slides. Every error names the file, the JSON pointer and the problem.
#include <cmath>
#include <sstream>

#include "shadelab/error.h"
#include "shadelab/figures/figure.h"
#include "shadelab/formats/json_reader.h"
#include "shadelab/formats/read_file.h"
#include "shadelab/scene.h"

namespace shadelab::figures {

namespace {

// Places, messages, typed readers and the parse: the scene loader's (json_reader.h).
using namespace formats::json_reader;

template <typename Enum>
std::vector<std::pair<std::string, Enum>> names_of(std::initializer_list<Enum> values) {
    std::vector<std::pair<std::string, Enum>> table;
    for (Enum e : values) table.emplace_back(std::string(to_string(e)), e);
    return table;
}

std::filesystem::path read_path(const Context& ctx, const Node& n) {
    const std::filesystem::path p = read_string(ctx, n, false);
    return p.is_relative() ? ctx.base_dir / p : p;
}

std::uint32_t read_index(const Context& ctx, const Node& n) {
    return std::uint32_t(read_int(ctx, n, 0, 4294967294));
}

int read_pixel(const Context& ctx, const Node& n) {
    return int(read_int(ctx, n, 0, kMaxImageSide - 1));
}

void read_selection(const Context& ctx, const Node& n, Selection& s) {
    const ObjectView o(
        ctx, n,
        {"object", "triangle", "scanline", "pixel", "vertex", "row", "azimuth", "elevation"});
    if (auto v = o.get("object")) s.object = read_index(ctx, *v);
    if (auto v = o.get("triangle")) s.triangle = read_index(ctx, *v);
    if (auto v = o.get("scanline")) s.scanline = read_pixel(ctx, *v);
    if (auto v = o.get("pixel")) s.pixel = read_pixel(ctx, *v);
    if (auto v = o.get("vertex")) s.vertex = read_index(ctx, *v);
    if (auto v = o.get("row")) s.row = read_pixel(ctx, *v);
    if (auto v = o.get("azimuth")) s.view_azimuth = read_float(ctx, *v, Range{-360.0, 360.0});
    if (auto v = o.get("elevation")) s.view_elevation = read_float(ctx, *v, Range{-90.0, 90.0});
}

Steps read_steps(const Context& ctx, const Node& n) {
    const ObjectView o(ctx, n, {"over", "first", "last"});
    Steps st;
    if (auto v = o.get("over"))
        st.pixels = read_enum<bool>(ctx, *v, {{"scanlines", false}, {"pixels", true}});
    if (auto v = o.get("first")) st.first = read_pixel(ctx, *v);
    if (auto v = o.get("last")) st.last = read_pixel(ctx, *v);
    if (st.first && st.last && *st.last < *st.first)
        ctx.fail(ErrorCode::OutOfRange, n.pointer + "/last",
                 "out of range, expected last >= first (" + std::to_string(*st.first) + "), got " +
                     std::to_string(*st.last));
    return st;
}

Request read_figure(const Context& ctx, const Node& n) {
    const ObjectView o(ctx, n,
                       {"kind", "scene", "selection", "language", "size", "format", "dpi",
                        "formulas", "grid", "font", "steps", "out", "lesson"});
    Request r;
    std::vector<std::pair<std::string, Kind>> kinds;
    for (Kind k : kAllKinds) kinds.emplace_back(std::string(to_string(k)), k);
    kinds.emplace_back(std::string(to_string(Kind::Lesson)), Kind::Lesson);  // not in the set
    r.kind = read_enum(ctx, o.require("kind", "one of " + kind_names()), kinds);
    r.out = read_path(ctx, o.require("out", "the file to write"));
    if (auto v = o.get("scene")) r.scene = read_path(ctx, *v);
    if (auto v = o.get("lesson")) r.lesson = read_path(ctx, *v);
    if (r.kind == Kind::Lesson && r.lesson.empty())
        ctx.fail(ErrorCode::MissingKey, child_pointer(n.pointer, "lesson"),
                 "missing key, expected the lesson file (lessons/lessons/*.json)");
    if (auto v = o.get("language"))
        r.language = read_enum<Language>(ctx, *v,
                                         {{"ja", Language::Japanese},
                                          {"en", Language::English},
                                          {"ja+en", Language::JapaneseEnglish}});
    if (auto v = o.get("size"))
        r.size = read_enum<Size>(
            ctx, *v, {{"slide", Size::Slide}, {"column", Size::Column}, {"a4", Size::A4}});
    std::string ext = r.out.extension().string();
    for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    r.format = ext == ".svg"                    ? Format::Svg
               : ext == ".png" || ext == ".gif" ? Format::Png
                                                : Format::Pdf;
    if (auto v = o.get("format"))
        r.format = read_enum(ctx, *v, names_of({Format::Pdf, Format::Svg, Format::Png}));
    if (auto v = o.get("dpi")) r.dpi = read_float(ctx, *v, Range{10.0, 1200.0});
    if (auto v = o.get("formulas")) r.formulas = read_bool(ctx, *v);
    if (auto v = o.get("grid")) r.grid = read_bool(ctx, *v);
    if (auto v = o.get("font")) r.font = read_string(ctx, *v);
    if (auto v = o.get("selection")) read_selection(ctx, *v, r.selection);
    const std::optional<Node> steps = o.get("steps");
    if (steps && r.kind == Kind::Lesson) {
        // A lesson's steps: "3" or "2-5".
        const std::string text = read_string(ctx, *steps);
        try {
            r.lesson_steps = parse_step_range(text);
        } catch (const InputError&) {
            ctx.fail(ErrorCode::BadArgument, steps->pointer,
                     "expected a step or a range of the lesson's steps, e.g. \"3\" or \"2-5\", "
                     "got " +
                         in_quotes(text));
        }
    } else if (steps) {
        if (r.kind != Kind::Scanline)
            ctx.fail(ErrorCode::BadArgument, steps->pointer,
                     "step sequences are made of the scanline figure only");
        r.steps = read_steps(ctx, *steps);
    }
    return r;
}

}  // namespace

std::vector<Request> load_spec(const std::filesystem::path& file) {
    const std::string text = formats::read_whole_file(
        file, file.string(),
        {"figure spec", kMaxSpecFileBytes, "kMaxSpecFileBytes in shadelab/figures/figure.h"});
    return parse_spec(text, file.string(), file.parent_path());
}

std::vector<Request> parse_spec(std::string_view text, const std::string& label,
                                const std::filesystem::path& base_dir) {
    const Context ctx{label, base_dir};
    const json doc = parse_json(
        text, label, {kMaxSpecJsonDepth, "kMaxSpecJsonDepth in shadelab/figures/figure.h"});
    const Node root{doc, ""};
    if (!doc.is_object() || !doc.contains("figures")) return {read_figure(ctx, root)};
    const ObjectView top(ctx, root, {"version", "figures"});
    if (auto v = top.get("version"))
        if (read_int(ctx, *v, 1, 1LL << 53) > 1)
            ctx.fail(ErrorCode::UnsupportedVersion, v->pointer,
                     "version " + v->value.dump() + " is newer than this build reads, expected 1");
    const Node list = top.require("figures", "an array of figures");
    require_array(ctx, list, 0, "an array of figures");
    if (list.value.empty())
        ctx.fail(ErrorCode::OutOfRange, list.pointer, "empty array, expected at least one figure");
    std::vector<Request> out;
    for (std::size_t k = 0; k < list.value.size(); ++k)
        out.push_back(read_figure(ctx, element(list, k)));
    return out;
}

}  // namespace shadelab::figures
