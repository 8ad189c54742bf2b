// Lesson files: JSON text -> Lesson, every error placed by its JSON pointer, then every step
// checked against the render of its state (lesson_check.cpp). The schema:
// docs/lesson-format.md. The steps are read by read_step.cpp and read_question.cpp.
//
// Index of this file
//   [SECTION] Texts and names
//   [SECTION] The document
#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lesson_reader.h"
#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/scene_file.h"

namespace shadelab::course {

// ------------------------------------------------------------------------------------------
// [SECTION] Texts and names
// ------------------------------------------------------------------------------------------

Text read_text(const Context& ctx, const Node& n) {
    const ObjectView o(ctx, n, {"ja", "en"});
    Text t;
    t.ja = read_string(ctx, o.require("ja", "the Japanese text"));
    t.en = read_string(ctx, o.require("en", "the English text"));
    if (t.ja.empty() || t.en.empty())
        ctx.fail(ErrorCode::OutOfRange, n.pointer, "empty text, expected both ja and en written");
    return t;
}

std::string pick(Language lang, const Text& t) {
    return shadelab::pick(lang, t.en, t.ja, Joined::Lines);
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

// ------------------------------------------------------------------------------------------
// [SECTION] The document
// ------------------------------------------------------------------------------------------

namespace {

using nlohmann::json;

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

}  // namespace

Lesson parse_lesson(std::string_view json_text, const std::string& file_label,
                    const std::filesystem::path& base_dir, bool check) {
    const Context ctx{file_label, base_dir};
    if (json_text.size() > kMaxLessonFileBytes)
        throw InputError(ErrorCode::LimitExceeded, file_label,
                         "lesson file of " + std::to_string(json_text.size()) +
                             " bytes, expected at most " + std::to_string(kMaxLessonFileBytes) +
                             " (kMaxLessonFileBytes in shadelab/course/lesson.h)");
    const json document = formats::json_reader::parse_json(
        json_text, file_label,
        {kMaxLessonJsonDepth, "kMaxLessonJsonDepth in shadelab/course/lesson.h"});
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
                     " steps (kMaxLessonSteps in shadelab/course/lesson.h)");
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
                             " (kMaxLessonFileBytes in shadelab/course/lesson.h)");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, label, "cannot read the lesson file");
    formats::note_input(file, "a lesson file");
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

}  // namespace shadelab::course
