// The JSON reading every ShadeLab file format shares: places and messages, typed readers,
// and the parse (bounded nesting, duplicate keys, syntax errors with line:column).
#include "shadelab/formats/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "shadelab/formats/display_text.h"

namespace shadelab::formats::json_reader {

// ------------------------------------------------------------------------------------------
// Places and messages
// ------------------------------------------------------------------------------------------

namespace {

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

}  // namespace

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
namespace {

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

}  // namespace

// A value as a message echoes it: at most kShownTextChars characters, "…" when cut.
std::string shown(const json& v, bool* whole) {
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

// Edit distance with transpositions (optimal string alignment), for "did you mean" on
// unknown keys and names: "pixle" is one from "pixel".
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                                d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

}  // namespace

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

std::string Context::place(const std::string& pointer) const {
    return file + ": " + (pointer.empty() ? std::string("(top level)") : pointer);
}

void Context::fail(ErrorCode code, const std::string& pointer, const std::string& message) const {
    throw InputError(code, place(pointer), message);
}

void Context::wrong_type(const Node& n, const std::string& expected) const {
    fail(ErrorCode::WrongType, n.pointer,
         "wrong type, expected " + expected + ", got " + describe_typed(n.value));
}

ObjectView::ObjectView(const Context& ctx, const Node& node, std::vector<std::string> keys)
    : ctx_(ctx), node_(node), keys_(std::move(keys)) {
    if (!node.value.is_object()) ctx.wrong_type(node, "an object");
    for (const auto& [key, value] : node.value.items()) {
        if (std::find(keys_.begin(), keys_.end(), key) == keys_.end())
            ctx.fail(ErrorCode::UnknownKey, child_pointer(node.pointer, display_text(key)),
                     "unknown key, expected one of " + join(keys_) + ", got " + in_quotes(key) +
                         suggestion(key, keys_));
    }
}

std::optional<Node> ObjectView::get(std::string_view key) const {
    const auto it = node_.value.find(key);
    if (it == node_.value.end()) return std::nullopt;
    return Node{*it, child_pointer(node_.pointer, key)};
}

Node ObjectView::require(std::string_view key, const std::string& expected) const {
    if (auto n = get(key)) return *n;
    ctx_.fail(ErrorCode::MissingKey, child_pointer(node_.pointer, key),
              "missing key, expected " + expected);
}

// ------------------------------------------------------------------------------------------
// Typed readers
// ------------------------------------------------------------------------------------------

std::string Range::words() const {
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

float read_float(const Context& ctx, const Node& n, const Range& range) {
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
long long read_int(const Context& ctx, const Node& n, long long lo, long long hi,
                   const char* limit) {
    const std::string words =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n.value.is_number()) ctx.wrong_type(n, words);
    const double v = n.value.get<double>();
    if (n.value.is_number_float() && v != std::floor(v)) ctx.wrong_type(n, words);
    if (v > double(hi) && limit)
        ctx.fail(ErrorCode::LimitExceeded, n.pointer,
                 "limit exceeded, expected at most " + std::to_string(hi) + " (" + limit +
                     "), got " + n.value.dump());
    if (!(v >= double(lo) && v <= double(hi)))
        ctx.fail(ErrorCode::OutOfRange, n.pointer,
                 "out of range, expected " + words + ", got " + n.value.dump());
    return static_cast<long long>(v);
}

bool read_bool(const Context& ctx, const Node& n) {
    if (!n.value.is_boolean()) ctx.wrong_type(n, "true or false");
    return n.value.get<bool>();
}

std::string read_string(const Context& ctx, const Node& n, bool allow_empty) {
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

glm::vec3 read_vec3(const Context& ctx, const Node& n, const Range& range) {
    require_array(ctx, n, 3, "an array of 3 numbers [x, y, z]");
    glm::vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[int(i)] = read_float(ctx, element(n, i), range);
    return v;
}

glm::vec3 read_colour(const Context& ctx, const Node& n, const Range& range) {
    if (n.value.is_number()) return glm::vec3(read_float(ctx, n, range));
    if (!n.value.is_array() || n.value.size() != 3)
        ctx.wrong_type(n, "an array of 3 numbers [r, g, b] or one number, each " + range.words());
    glm::vec3 v;
    for (std::size_t i = 0; i < 3; ++i) v[int(i)] = read_float(ctx, element(n, i), range);
    return v;
}

// ------------------------------------------------------------------------------------------
// The document
// ------------------------------------------------------------------------------------------

namespace {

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
void check_nesting(std::string_view text, const std::string& file, const DepthLimit& limit) {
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
            if (++depth > limit.levels)
                throw InputError(ErrorCode::LimitExceeded, file + ":" + line_column(text, i),
                                 "JSON nested deeper than " + std::to_string(limit.levels) +
                                     " levels (" + limit.name + ")");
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

}  // namespace

json parse_json(std::string_view text, const std::string& file, const DepthLimit& limit) {
    check_nesting(text, file, limit);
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

}  // namespace shadelab::formats::json_reader
