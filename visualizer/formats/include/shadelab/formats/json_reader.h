// Reading a JSON document the way every ShadeLab file is read (scenes, lessons, figure
// specs): the text parsed with its nesting bounded and duplicate keys refused, then each value
// read through a typed reader that names, on failure, the file, the JSON pointer (RFC 6901)
// and the problem:
//     scene.json: /objects/2/radius: out of range, expected a number > 0, got -1
// One copy of this scaffolding serves all the formats, so their messages read alike.
#pragma once

#include <cfloat>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "shadelab/error.h"

namespace shadelab::formats::json_reader {

using nlohmann::json;

// ---- Places and messages ----------------------------------------------------------------

// A value in the document and its JSON pointer, e.g. "/objects/2/radius".
struct Node {
    const json& value;
    std::string pointer;
};

std::string child_pointer(const std::string& parent, std::string_view key);
std::string child_pointer(const std::string& parent, std::size_t index);
Node element(const Node& n, std::size_t i);

// A key or string as a message shows it: quoted, control characters escaped, cut with "…".
std::string in_quotes(std::string_view text);
// A value as a message echoes it: at most kShownTextChars characters, "…" when cut. Costs no
// more than its first few elements however large the value.
std::string shown(const json& v, bool* whole = nullptr);
// "a string \"640\"", "an array [1,2]", "null": the value and its type, for wrong types.
std::string describe_typed(const json& v);
// " (did you mean \"radius\"?)" when a candidate is close (edit distance with
// transpositions: "pixle" is one from "pixel"), else "".
std::string suggestion(std::string_view got, const std::vector<std::string>& candidates);
std::string join(const std::vector<std::string>& items);
// 1-based "line:column" of a 0-based byte offset.
std::string line_column(std::string_view text, std::size_t offset);

// The file being read: its label for messages and the directory its relative paths start from.
struct Context {
    std::string file;
    std::filesystem::path base_dir;

    std::string place(const std::string& pointer) const;
    [[noreturn]] void fail(ErrorCode code, const std::string& pointer,
                           const std::string& message) const;
    [[noreturn]] void wrong_type(const Node& n, const std::string& expected) const;
};

// An object whose keys have been checked against the ones its schema allows.
class ObjectView {
public:
    ObjectView(const Context& ctx, const Node& node, std::vector<std::string> keys);
    bool has(std::string_view key) const { return node_.value.contains(key); }
    std::optional<Node> get(std::string_view key) const;
    Node require(std::string_view key, const std::string& expected) const;
    const std::string& pointer() const { return node_.pointer; }

private:
    const Context& ctx_;
    const Node& node_;
    std::vector<std::string> keys_;
};

// ---- Typed readers ------------------------------------------------------------------------

// An allowed interval of numbers, and the words that describe it in a message.
struct Range {
    double lo = -double(FLT_MAX);
    double hi = double(FLT_MAX);
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string words() const;  // "a number in [0, 1]", "a number > 0", "a finite number"
};
inline constexpr Range kAnyFinite{};
inline constexpr Range kUnit{0.0, 1.0};
inline constexpr Range kNonNegative{0.0, double(FLT_MAX)};
inline constexpr Range kPositive{0.0, double(FLT_MAX), true};

// A number in `range` that is also a float's: finite, and 0 or at least FLT_MIN in size (a
// check made in double alone would pass 1e-50 as "> 0", and the float would be 0).
float read_float(const Context& ctx, const Node& n, const Range& range = kAnyFinite);
// A whole number in [lo, hi]. Above hi is a size limit (LimitExceeded) when `limit` names
// the constant to raise (e.g. "kMaxTriangles in shadelab/formats/scene_file.h").
long long read_int(const Context& ctx, const Node& n, long long lo, long long hi,
                   const char* limit = nullptr);
bool read_bool(const Context& ctx, const Node& n);
std::string read_string(const Context& ctx, const Node& n, bool allow_empty = true);
// An array of exactly `count` elements (0: any length), `words` saying what is expected.
void require_array(const Context& ctx, const Node& n, std::size_t count, const std::string& words);
glm::vec3 read_vec3(const Context& ctx, const Node& n, const Range& range = kAnyFinite);
// [r, g, b], or one number for grey (r = g = b), each in `range`.
glm::vec3 read_colour(const Context& ctx, const Node& n, const Range& range);

// One of the names of `table`, e.g. {{"flat", ShadingMode::Flat}, …}.
template <typename Enum>
Enum read_enum(const Context& ctx, const Node& n,
               const std::vector<std::pair<std::string, Enum>>& table) {
    std::vector<std::string> names, bare;
    for (const auto& entry : table) {
        names.push_back("\"" + entry.first + "\"");
        bare.push_back(entry.first);
    }
    if (!n.value.is_string()) ctx.wrong_type(n, "one of " + join(names));
    const std::string& s = n.value.get_ref<const json::string_t&>();
    for (const auto& [name, value] : table)
        if (name == s) return value;
    ctx.fail(ErrorCode::OutOfRange, n.pointer,
             "unknown value, expected one of " + join(names) + ", got " + in_quotes(s) +
                 suggestion(s, bare));
}

// ---- The document -------------------------------------------------------------------------

// How deep a document may nest, and the constant's name for the message.
struct DepthLimit {
    std::size_t levels;
    const char* name;  // e.g. "kMaxJsonDepth in shadelab/formats/scene_file.h"
};

// Parses `text` (labelled `file` in messages). Before anything recursive reads it, the
// nesting is bounded (a linear scan of the brackets); syntax errors are placed at the
// offending token's line:column; a key given twice in one object is an error naming both
// places; a number beyond a double ("1e400") is placed too. Throws InputError.
json parse_json(std::string_view text, const std::string& file, const DepthLimit& limit);

}  // namespace shadelab::formats::json_reader
