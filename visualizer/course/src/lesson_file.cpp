// Lesson files: JSON text -> Lesson, every error placed by its JSON pointer, then every step
// checked against the render of its state (lesson_check.cpp). The schema:
// docs/lesson-format.md. The steps are read by read_step.cpp and read_question.cpp.
//
// Index of this file
//   [SECTION] Texts and names
//   [SECTION] The document
#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lesson_reader.h"
#include "shadelab/error.h"
#include "shadelab/formats/read_file.h"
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
    // Text is shown on a terminal, in the window and on slides: a control character (a NUL,
    // which cut the printed text, or ESC, which began a terminal's escape code) is refused;
    // a line break and a tab are text.
    for (const auto& [key, text] :
         {std::pair<const char*, const std::string*>{"ja", &t.ja}, {"en", &t.en}})
        for (std::size_t i = 0; i < text->size(); ++i) {
            const auto c = static_cast<unsigned char>((*text)[i]);
            if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
                char code[8];
                std::snprintf(code, sizeof code, "U+%04X", unsigned(c));
                ctx.fail(ErrorCode::OutOfRange, child_pointer(n.pointer, key),
                         std::string("a control character ") + code + " at byte " +
                             std::to_string(i) +
                             ", expected printable text (a line break or a tab at most)");
            }
        }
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

// A file's stem as a lesson id, which the progress file (JSON, UTF-8 only) keeps: a name that
// is not UTF-8 (Shift_JIS from a Windows zip) has each byte outside a valid sequence written
// as %XX, and every '%' as %25, so two names never give one id.
std::string id_of_name(const std::string& name) {
    static const char* const hex = "0123456789ABCDEF";
    std::string out;
    auto escape = [&](unsigned char c) {
        out += '%';
        out += hex[c >> 4];
        out += hex[c & 15];
    };
    const auto* p = reinterpret_cast<const unsigned char*>(name.data());
    const std::size_t n = name.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = p[i];
        std::size_t len = c < 0x80         ? 1
                          : (c >> 5) == 6  ? 2
                          : (c >> 4) == 14 ? 3
                          : (c >> 3) == 30 ? 4
                                           : 0;
        bool ok = len > 0 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) ok = (p[i + k] & 0xC0) == 0x80;
        if (ok && len > 1) {  // no overlong forms, surrogates or code points past U+10FFFF
            std::uint32_t cp = c & (0x7F >> len);
            for (std::size_t k = 1; k < len; ++k) cp = cp << 6 | (p[i + k] & 0x3F);
            const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
            ok = cp >= least[len] && cp <= 0x10FFFF && (cp < 0xD800 || cp > 0xDFFF);
        }
        if (!ok) {
            escape(c);
            ++i;
        } else if (c == '%') {
            escape(c);
            ++i;
        } else {
            out.append(name, i, len);
            i += len;
        }
    }
    return out;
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
    lesson.id = id_of_name(std::filesystem::path(file_label).stem().string());
    if (auto v = top.get("id")) lesson.id = read_string(ctx, *v);
    if (lesson.id.size() > kMaxLessonIdBytes)
        ctx.fail(
            ErrorCode::LimitExceeded, top.has("id") ? "/id" : "",
            "a lesson id of " + std::to_string(lesson.id.size()) + " bytes, expected at most " +
                std::to_string(kMaxLessonIdBytes) +
                " (kMaxLessonIdBytes in shadelab/course/lesson.h): the progress file keeps it");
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
            // [x0, y0, x1, y1) holds no pixel unless x0 < x1 and y0 < y1 (an inverted one
            // used to pass here and fail later as "not in the trace").
            if (region[2] <= region[0] || region[3] <= region[1])
                ctx.fail(ErrorCode::OutOfRange, r->pointer,
                         "an empty region [" + std::to_string(region[0]) + ", " +
                             std::to_string(region[1]) + ", " + std::to_string(region[2]) + ", " +
                             std::to_string(region[3]) +
                             "), expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1");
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
    const std::string text = formats::read_whole_file(
        file, label,
        {"lesson", kMaxLessonFileBytes, "kMaxLessonFileBytes in shadelab/course/lesson.h"});
    return parse_lesson(text, label, file.parent_path(), check);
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
