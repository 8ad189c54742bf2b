// Figure specs: JSON files naming figures as data (docs/figures.md), so a course keeps its
// figures beside its slides. Every error names the file, the JSON pointer and the problem.
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "shadelab/error.h"
#include "shadelab/figures/figure.h"
#include "shadelab/formats/display_text.h"

namespace shadelab::figures {

namespace {

using nlohmann::json;

struct Reader {
    std::string file;
    std::filesystem::path base;

    [[noreturn]] void fail(ErrorCode code, const std::string& pointer,
                           const std::string& message) const {
        throw InputError(code, file + ": " + (pointer.empty() ? "/" : pointer), message);
    }

    static std::string type_name(const json& v) {
        if (v.is_null()) return "null";
        if (v.is_boolean()) return "a boolean";
        if (v.is_number()) return "a number";
        if (v.is_string()) return "a string";
        if (v.is_array()) return "an array";
        return "an object";
    }

    void keys(const json& obj, const std::string& at,
              std::initializer_list<const char*> allowed) const {
        if (!obj.is_object())
            fail(ErrorCode::WrongType, at, "expected an object, got " + type_name(obj));
        for (auto it = obj.begin(); it != obj.end(); ++it) {
            bool ok = false;
            for (const char* k : allowed) ok = ok || it.key() == k;
            if (ok) continue;
            std::string list;
            for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
            fail(ErrorCode::UnknownKey, at + "/" + it.key(),
                 "unknown key '" + formats::display_text(it.key()) + "', expected one of: " + list);
        }
    }

    std::string string(const json& v, const std::string& at) const {
        if (!v.is_string())
            fail(ErrorCode::WrongType, at, "expected a string, got " + type_name(v));
        return v.get<std::string>();
    }

    std::int64_t integer(const json& v, const std::string& at, std::int64_t lo,
                         std::int64_t hi) const {
        if (!v.is_number_integer() &&
            !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
            fail(ErrorCode::WrongType, at, "expected a whole number, got " + type_name(v));
        const double d = v.get<double>();
        if (!(d >= double(lo) && d <= double(hi)))
            fail(ErrorCode::OutOfRange, at,
                 "expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                     v.dump());
        return std::int64_t(d);
    }

    double number(const json& v, const std::string& at, double lo, double hi) const {
        if (!v.is_number())
            fail(ErrorCode::WrongType, at, "expected a number, got " + type_name(v));
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < lo || d > hi)
            fail(ErrorCode::OutOfRange, at,
                 "expected a number from " + json(lo).dump() + " to " + json(hi).dump() + ", got " +
                     v.dump());
        return d;
    }

    bool boolean(const json& v, const std::string& at) const {
        if (!v.is_boolean())
            fail(ErrorCode::WrongType, at, "expected true or false, got " + type_name(v));
        return v.get<bool>();
    }

    std::filesystem::path path(const json& v, const std::string& at) const {
        const std::filesystem::path p = string(v, at);
        if (p.empty()) fail(ErrorCode::OutOfRange, at, "expected a file name, got an empty string");
        return p.is_relative() ? base / p : p;
    }

    Request figure(const json& f, const std::string& at) const {
        keys(f, at,
             {"kind", "scene", "selection", "language", "size", "format", "dpi", "formulas", "grid",
              "font", "steps", "out", "lesson"});
        Request r;
        if (!f.contains("kind"))
            fail(ErrorCode::MissingKey, at, "missing key 'kind' (" + kind_names() + ")");
        const std::string kind = string(f["kind"], at + "/kind");
        const auto k = parse_kind(kind);
        if (!k)
            fail(ErrorCode::BadReference, at + "/kind",
                 "unknown figure kind '" + formats::display_text(kind) +
                     "', expected one of: " + kind_names());
        r.kind = *k;
        if (!f.contains("out"))
            fail(ErrorCode::MissingKey, at, "missing key 'out' (the file to write)");
        r.out = path(f["out"], at + "/out");
        if (f.contains("scene")) r.scene = path(f["scene"], at + "/scene");
        if (f.contains("lesson")) r.lesson = path(f["lesson"], at + "/lesson");
        if (r.kind == Kind::Lesson && r.lesson.empty())
            fail(ErrorCode::MissingKey, at, "missing key 'lesson' (the lesson file)");
        if (f.contains("language")) {
            const std::string l = string(f["language"], at + "/language");
            if (l == "ja")
                r.language = Language::Japanese;
            else if (l == "en")
                r.language = Language::English;
            else if (l == "ja+en")
                r.language = Language::JapaneseEnglish;
            else
                fail(ErrorCode::OutOfRange, at + "/language",
                     "expected \"ja\", \"en\" or \"ja+en\", got \"" + formats::display_text(l) +
                         "\"");
        }
        if (f.contains("size")) {
            const std::string s = string(f["size"], at + "/size");
            if (s == "slide")
                r.size = Size::Slide;
            else if (s == "column")
                r.size = Size::Column;
            else if (s == "a4")
                r.size = Size::A4;
            else
                fail(ErrorCode::OutOfRange, at + "/size",
                     "expected \"slide\", \"column\" or \"a4\", got \"" + formats::display_text(s) +
                         "\"");
        }
        std::string ext = r.out.extension().string();
        for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        r.format = ext == ".svg"                    ? Format::Svg
                   : ext == ".png" || ext == ".gif" ? Format::Png
                                                    : Format::Pdf;
        if (f.contains("format")) {
            const std::string s = string(f["format"], at + "/format");
            if (s == "pdf")
                r.format = Format::Pdf;
            else if (s == "svg")
                r.format = Format::Svg;
            else if (s == "png")
                r.format = Format::Png;
            else
                fail(ErrorCode::OutOfRange, at + "/format",
                     "expected \"pdf\", \"svg\" or \"png\", got \"" + formats::display_text(s) +
                         "\"");
        }
        if (f.contains("dpi")) r.dpi = number(f["dpi"], at + "/dpi", 10, 1200);
        if (f.contains("formulas")) r.formulas = boolean(f["formulas"], at + "/formulas");
        if (f.contains("grid")) r.grid = boolean(f["grid"], at + "/grid");
        if (f.contains("font")) r.font = string(f["font"], at + "/font");
        if (f.contains("selection")) {
            const json& s = f["selection"];
            const std::string sp = at + "/selection";
            keys(s, sp,
                 {"object", "triangle", "scanline", "pixel", "vertex", "row", "azimuth",
                  "elevation"});
            const std::int64_t big = 4294967294;
            if (s.contains("object"))
                r.selection.object = std::uint32_t(integer(s["object"], sp + "/object", 0, big));
            if (s.contains("triangle"))
                r.selection.triangle =
                    std::uint32_t(integer(s["triangle"], sp + "/triangle", 0, big));
            if (s.contains("scanline"))
                r.selection.scanline = int(integer(s["scanline"], sp + "/scanline", 0, 8191));
            if (s.contains("pixel"))
                r.selection.pixel = int(integer(s["pixel"], sp + "/pixel", 0, 8191));
            if (s.contains("vertex"))
                r.selection.vertex = std::uint32_t(integer(s["vertex"], sp + "/vertex", 0, big));
            if (s.contains("row")) r.selection.row = int(integer(s["row"], sp + "/row", 0, 8191));
            if (s.contains("azimuth"))
                r.selection.view_azimuth = number(s["azimuth"], sp + "/azimuth", -360, 360);
            if (s.contains("elevation"))
                r.selection.view_elevation = number(s["elevation"], sp + "/elevation", -90, 90);
        }
        if (f.contains("steps") && r.kind == Kind::Lesson) {
            // A lesson's steps: "3" or "2-5".
            const std::string text = string(f["steps"], at + "/steps");
            try {
                r.lesson_steps = parse_step_range(text);
            } catch (const InputError&) {
                fail(ErrorCode::BadArgument, at + "/steps",
                     "expected a step or a range of the lesson's steps, e.g. \"3\" or \"2-5\", "
                     "got \"" +
                         formats::display_text(text) + "\"");
            }
        } else if (f.contains("steps")) {
            const json& s = f["steps"];
            const std::string sp = at + "/steps";
            keys(s, sp, {"over", "first", "last"});
            Steps st;
            if (s.contains("over")) {
                const std::string over = string(s["over"], sp + "/over");
                if (over == "pixels")
                    st.pixels = true;
                else if (over != "scanlines")
                    fail(ErrorCode::OutOfRange, sp + "/over",
                         "expected \"scanlines\" or \"pixels\", got \"" +
                             formats::display_text(over) + "\"");
            }
            if (s.contains("first")) st.first = int(integer(s["first"], sp + "/first", 0, 8191));
            if (s.contains("last")) st.last = int(integer(s["last"], sp + "/last", 0, 8191));
            if (st.first && st.last && *st.last < *st.first)
                fail(ErrorCode::OutOfRange, sp + "/last",
                     "expected last >= first (" + std::to_string(*st.first) + "), got " +
                         std::to_string(*st.last));
            if (r.kind != Kind::Scanline)
                fail(ErrorCode::BadArgument, sp,
                     "step sequences are made of the scanline figure only");
            r.steps = st;
        }
        return r;
    }
};

}  // namespace

std::vector<Request> load_spec(const std::filesystem::path& file) {
    Reader rd{file.string(), file.parent_path()};
    std::ifstream in(file, std::ios::binary);
    std::error_code ec;
    if (!in || std::filesystem::is_directory(file, ec))
        throw InputError(ErrorCode::MissingFile, file.string(),
                         "cannot read the figure spec (no such file?)");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (text.size() > (1u << 20))
        throw InputError(ErrorCode::LimitExceeded, file.string(), "a figure spec is at most 1 MiB");
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
            if (text[i] == '\n')
                ++line, column = 1;
            else
                ++column;
        }
        std::string what = e.what();
        const std::size_t colon = what.find("error: ");
        if (colon != std::string::npos) what = what.substr(colon + 7);
        throw InputError(ErrorCode::ParseError,
                         file.string() + ":" + std::to_string(line) + ":" + std::to_string(column),
                         "not valid JSON: " + what);
    }
    std::vector<Request> out;
    if (!doc.is_object())
        rd.fail(ErrorCode::WrongType, "", "expected an object, got " + Reader::type_name(doc));
    if (doc.contains("figures")) {
        rd.keys(doc, "", {"version", "figures"});
        if (doc.contains("version") && rd.integer(doc["version"], "/version", 1, 1000) != 1)
            rd.fail(ErrorCode::UnsupportedVersion, "/version",
                    "this build reads version 1, got " + doc["version"].dump());
        const json& list = doc["figures"];
        if (!list.is_array())
            rd.fail(ErrorCode::WrongType, "/figures",
                    "expected an array, got " + Reader::type_name(list));
        if (list.empty())
            rd.fail(ErrorCode::OutOfRange, "/figures", "expected at least one figure");
        for (std::size_t k = 0; k < list.size(); ++k)
            out.push_back(rd.figure(list[k], "/figures/" + std::to_string(k)));
    } else {
        out.push_back(rd.figure(doc, ""));
    }
    return out;
}

}  // namespace shadelab::figures
