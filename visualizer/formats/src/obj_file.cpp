// OBJ meshes through tinyobjloader, with errors that name the file and the OBJ line.
// tinyobjloader parses the coordinates; a light pass of our own remembers which line holds
// the k-th `v` and `vn` record (so that a problem found after parsing can name its line),
// reads the faces itself (tinyobjloader drops faces of fewer than 3 vertices, and turns a
// relative index before the start into "no normal", without a word), and checks what
// tinyobjloader would otherwise accept silently: a coordinate that is not a decimal number
// ("0x10" reads as 0) or not finite as a float, a NUL byte (the line ends there for it).
#include "shadelab/formats/obj_file.h"

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "direction.h"
#include "shadelab/error.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/read_file.h"

namespace shadelab::formats {

namespace {

constexpr std::uintmax_t kMaxObjFileBytes = 256u << 20;  // 256 MiB

// What our own pass reads: the line of each `v` and `vn` record (so that a problem found
// after parsing can name its line), how many `vt` records there are, and every face with its
// indices resolved (0-based) and its line. tinyobjloader supplies only the coordinates.
struct Face {
    std::size_t line = 0;
    std::array<long long, 3> v{};             // position indices
    std::array<long long, 3> vn{-1, -1, -1};  // normal indices, -1 when the corner has none
};
struct ObjScan {
    std::vector<std::size_t> v;   // `v x y z` lines
    std::vector<std::size_t> vn;  // `vn x y z` lines
    std::size_t vt = 0;           // `vt` records
    std::vector<Face> faces;
};

std::string at_line(const std::string& file, std::size_t line) {
    return file + ":" + std::to_string(line);
}

// A word as a message echoes it: control characters escaped, at most 60 characters.
std::string in_quotes(std::string_view word) {
    return "\"" + display_text(word) + "\"";
}

// Splits one record's arguments on blanks, as tinyobjloader does.
std::vector<std::string_view> split_blanks(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

// A decimal number as tinyobjloader reads one in full: [+-] digits [. digits] [e [+-] digits],
// or [+-] . digits [...]. Anything else ("0x10", "1,5", "nan") it would read in part, or as
// 0, without a word.
bool is_decimal(std::string_view w) {
    std::size_t i = 0;
    auto digits = [&] {
        const std::size_t start = i;
        while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i;
        return i - start;
    };
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    const std::size_t whole = digits();
    std::size_t fraction = 0;
    if (i < w.size() && w[i] == '.') {
        ++i;
        fraction = digits();
    }
    if (whole == 0 && fraction == 0) return false;
    if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
        ++i;
        if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == w.size();
}

// Checks the first three arguments of a `v` or `vn` record: numbers, finite as float.
void check_coordinates(std::string_view args, const char* what, const std::string& place) {
    const std::vector<std::string_view> words = split_blanks(args);
    if (words.size() < 3)
        throw InputError(ErrorCode::ParseError, place,
                         std::string(what) + " with " + std::to_string(words.size()) +
                             " coordinates, expected 3 (x y z)");
    for (int k = 0; k < 3; ++k) {
        const std::string word(words[std::size_t(k)]);
        const double value = std::strtod(word.c_str(), nullptr);
        if (!is_decimal(word)) {
            // "nan", "inf", "infinity": numbers, but not finite ones.
            char* end = nullptr;
            std::strtod(word.c_str(), &end);
            const bool special = end == word.c_str() + word.size() && !std::isfinite(value) &&
                                 word.find_first_of("xX") == std::string::npos;
            if (special)
                throw InputError(ErrorCode::BadGeometry, place,
                                 std::string(what) +
                                     " coordinate is not finite, expected a finite decimal "
                                     "number, got " +
                                     in_quotes(word));
            throw InputError(ErrorCode::ParseError, place,
                             std::string(what) +
                                 " coordinate is not a number, expected a "
                                 "decimal number, got " +
                                 in_quotes(word));
        }
        // A coordinate beyond FLT_MAX would become inf in the float mesh: stop it here.
        if (!std::isfinite(value) || std::fabs(value) > double(FLT_MAX))
            throw InputError(ErrorCode::BadGeometry, place,
                             std::string(what) +
                                 " coordinate is not finite as a float, "
                                 "expected |x| <= 3.4e38, got " +
                                 display_text(word));
    }
}

// One index of a face corner: a non-zero integer, 1-based or, negative, relative to the
// records read so far (-1 is the last one). Returns the 0-based index, or throws naming
// the line. Positive indices may name records further down; load_obj checks those against
// the totals.
long long corner_index(std::string_view word, std::string_view part, const char* what,
                       const char* tag, std::size_t so_far, const std::string& place) {
    std::size_t i = 0;
    const bool negative = !part.empty() && part[0] == '-';
    if (!part.empty() && (part[0] == '-' || part[0] == '+')) ++i;
    long long value = 0;
    const std::size_t digits_start = i;
    for (; i < part.size() && part[i] >= '0' && part[i] <= '9'; ++i) {
        value = value * 10 + (part[i] - '0');
        if (value > (1ll << 31))
            throw InputError(ErrorCode::BadReference, place,
                             std::string(what) + " index " + in_quotes(part) +
                                 " is too large, expected at most 2147483647");
    }
    if (i != part.size() || i == digits_start)
        throw InputError(ErrorCode::ParseError, place,
                         "face corner " + in_quotes(word) + ": " + what +
                             " index is not an integer, expected i, i/t, i//n or i/t/n");
    if (value == 0)
        throw InputError(ErrorCode::BadReference, place,
                         "face corner " + in_quotes(word) + ": " + what +
                             " index 0, expected 1-based indices (or negative, relative ones)");
    if (!negative) return value - 1;
    if (value > static_cast<long long>(so_far))
        throw InputError(ErrorCode::BadReference, place,
                         "face corner " + in_quotes(word) + ": relative " + what + " index -" +
                             std::to_string(value) + " points before the first, expected -1..-" +
                             std::to_string(so_far) + " (" + std::to_string(so_far) + " `" + tag +
                             "` lines so far)");
    return static_cast<long long>(so_far) - value;
}

// The light pass: records lines, checks coordinates, reads faces.
ObjScan scan_lines(const std::string& text, const std::string& file) {
    ObjScan scan;
    std::size_t line = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        // Line ends as tinyobjloader's safeGetline sees them: "\n", "\r\n" or a lone "\r".
        std::size_t end = text.find_first_of("\r\n", pos);
        if (end == std::string::npos) end = text.size();
        std::string_view record(text.data() + pos, end - pos);
        ++line;
        pos = end;
        if (pos < text.size() && text[pos] == '\r') ++pos;
        if (pos < text.size() && text[pos] == '\n' && (pos == end || text[end] == '\r')) ++pos;

        // tinyobjloader reads each line as a C string: a NUL would silently end it early.
        if (const std::size_t nul = record.find('\0'); nul != std::string_view::npos)
            throw InputError(ErrorCode::ParseError, at_line(file, line),
                             "NUL byte at column " + std::to_string(nul + 1) +
                                 ", expected text (is this a binary file?)");
        const std::size_t first = record.find_first_not_of(" \t");
        if (first == std::string_view::npos) continue;
        record.remove_prefix(first);
        auto is_blank = [](char c) { return c == ' ' || c == '\t'; };
        auto is_record = [&](std::string_view tag) {
            return record.substr(0, tag.size()) == tag &&
                   (record.size() == tag.size() || is_blank(record[tag.size()]));
        };
        const std::string place = at_line(file, line);
        if (is_record("v")) {
            // "v" alone is no vertex for tinyobjloader: every later index would shift.
            if (record.size() == 1)
                throw InputError(ErrorCode::ParseError, place,
                                 "vertex with 0 coordinates, expected 3 (x y z)");
            scan.v.push_back(line);
            check_coordinates(record.substr(2), "vertex", place);
        } else if (is_record("vn")) {
            if (record.size() == 2)
                throw InputError(ErrorCode::ParseError, place,
                                 "normal with 0 coordinates, expected 3 (x y z)");
            scan.vn.push_back(line);
            check_coordinates(record.substr(3), "normal", place);
        } else if (is_record("vt")) {
            if (record.size() > 2) ++scan.vt;
        } else if (is_record("f")) {
            std::string_view corners = record.substr(1);
            corners = corners.substr(0, corners.find('#'));  // a trailing comment
            const std::vector<std::string_view> words = split_blanks(corners);
            if (words.size() != 3)
                throw InputError(ErrorCode::BadGeometry, place,
                                 "face with " + std::to_string(words.size()) +
                                     " vertices; only triangles are read (triangulate on "
                                     "export)");
            Face face;
            face.line = line;
            for (std::size_t c = 0; c < 3; ++c) {
                const std::string_view word = words[c];
                // i, i/t, i//n, i/t/n
                std::string_view parts[3];
                std::size_t count = 0;
                std::size_t from = 0;
                while (count < 3) {
                    const std::size_t slash = word.find('/', from);
                    parts[count++] = word.substr(from, slash - from);
                    if (slash == std::string_view::npos) break;
                    from = slash + 1;
                    if (count == 3)
                        throw InputError(ErrorCode::ParseError, place,
                                         "face corner " + in_quotes(word) +
                                             " has more than 3 parts, expected i, i/t, i//n or "
                                             "i/t/n");
                }
                face.v[c] = corner_index(word, parts[0], "vertex", "v", scan.v.size(), place);
                if (count >= 2 && !(count == 3 && parts[1].empty()))
                    corner_index(word, parts[1], "texture", "vt", scan.vt, place);
                if (count == 3)
                    face.vn[c] =
                        corner_index(word, parts[2], "normal", "vn", scan.vn.size(), place);
            }
            scan.faces.push_back(face);
        }
    }
    return scan;
}

// tinyobjloader reports "... line N.)" for the syntax errors it detects.
std::string place_from_tinyobj(const std::string& err, const std::string& file) {
    const std::size_t at = err.rfind("line ");
    if (at == std::string::npos) return file;
    const std::size_t line = std::strtoul(err.c_str() + at + 5, nullptr, 10);
    return line > 0 ? at_line(file, line) : file;
}

}  // namespace

Mesh load_obj(const std::filesystem::path& file) {
    const std::string label = file.string();
    const std::string text =
        read_whole_file(file, label, {"OBJ", kMaxObjFileBytes, "kMaxObjFileBytes in obj_file.cpp"});
    return parse_obj(text, label);
}

Mesh parse_obj(std::string_view obj_text, const std::string& label) {
    std::string text(obj_text);
    // A UTF-8 byte order mark (some Windows editors write one) is not part of the first line:
    // tinyobjloader would read "\xEF\xBB\xBFv 1 2 3" as an unknown record and lose the vertex.
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);

    // 1. Our light pass: lines, coordinates, faces and their indices.
    const ObjScan scan = scan_lines(text, label);

    // 2. tinyobjloader parses the coordinates; triangulation off, since only triangles reach
    //    it. Its faces are not used: ours carry their lines and every index as written.
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn;
    std::string err;
    std::istringstream stream(text);
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream,
                                     /*readMatFn=*/nullptr, /*triangulate=*/false,
                                     /*default_vcols_fallback=*/false);
    if (!ok) {
        std::string problem = err.empty() ? std::string("unreadable OBJ") : err;
        while (!problem.empty() && (problem.back() == '\n' || problem.back() == '\r'))
            problem.pop_back();
        throw InputError(ErrorCode::ParseError, place_from_tinyobj(err, label), problem);
    }

    const std::size_t vertex_total = attrib.vertices.size() / 3;
    const std::size_t normal_total = attrib.normals.size() / 3;
    // Our pass and tinyobjloader must agree on which lines are records, or indices shift.
    if (vertex_total != scan.v.size() || normal_total != scan.vn.size())
        throw InputError(ErrorCode::ParseError, label,
                         "unreadable OBJ: tinyobjloader read " + std::to_string(vertex_total) +
                             " `v` and " + std::to_string(normal_total) + " `vn` records, " +
                             "the line scan " + std::to_string(scan.v.size()) + " and " +
                             std::to_string(scan.vn.size()));
    Mesh mesh;
    mesh.positions.reserve(vertex_total);
    for (std::size_t i = 0; i < vertex_total; ++i)
        mesh.positions.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                                    attrib.vertices[3 * i + 2]);

    // 3. Faces in file order, each with its line.
    std::vector<long long> normal_of(vertex_total, -1);  // the `vn` paired with each vertex
    bool normals_usable = normal_total > 0;
    mesh.triangles.reserve(scan.faces.size());
    for (const Face& face : scan.faces) {
        const std::string place = at_line(label, face.line);
        Triangle t{};
        for (std::size_t c = 0; c < 3; ++c) {
            const long long v = face.v[c];
            const long long vn = face.vn[c];
            if (std::size_t(v) >= vertex_total)
                throw InputError(ErrorCode::BadReference, place,
                                 "face vertex " + std::to_string(c + 1) + " refers to vertex " +
                                     std::to_string(v + 1) + ", expected 1.." +
                                     std::to_string(vertex_total) + " (the file has " +
                                     std::to_string(vertex_total) + " `v` lines)");
            if (vn >= 0 && std::size_t(vn) >= normal_total)
                throw InputError(ErrorCode::BadReference, place,
                                 "face vertex " + std::to_string(c + 1) + " refers to normal " +
                                     std::to_string(vn + 1) + ", expected 1.." +
                                     std::to_string(normal_total) + " (the file has " +
                                     std::to_string(normal_total) + " `vn` lines)");
            t[c] = std::uint32_t(v);
            // A vertex paired with two different normals (a hard edge) cannot keep one
            // per-vertex normal: fall back to averaging, as the lecture does.
            long long& paired = normal_of[std::size_t(v)];
            if (vn < 0) {
                normals_usable = false;
            } else if (paired < 0) {
                paired = vn;
            } else if (paired != vn) {
                const float* a = &attrib.normals[3 * std::size_t(paired)];
                const float* b = &attrib.normals[3 * std::size_t(vn)];
                if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) normals_usable = false;
            }
        }
        mesh.triangles.push_back(t);
    }
    if (mesh.triangles.empty())
        throw InputError(ErrorCode::BadGeometry, label,
                         "no triangles, expected at least one `f` line");

    // 4. Explicit normals when every vertex in a face has exactly one, else none (averaged).
    if (normals_usable) {
        mesh.normals.assign(vertex_total, glm::vec3(0.0f));
        for (std::size_t i = 0; i < vertex_total; ++i) {
            if (normal_of[i] < 0) {
                // A vertex in no face: give it a harmless unit normal; it is never lit.
                mesh.normals[i] = glm::vec3(0.0f, 0.0f, 1.0f);
                continue;
            }
            const float* n = &attrib.normals[3 * std::size_t(normal_of[i])];
            if (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f)
                throw InputError(ErrorCode::BadGeometry,
                                 at_line(label, scan.vn[std::size_t(normal_of[i])]),
                                 "normal has zero length, expected a non-zero vector");
            // Only the direction is used: one too long or too short for float arithmetic
            // (vn 3e38 3e38 3e38, vn 1e-30 0 0) is scaled, not turned into 0 or NaN.
            mesh.normals[i] = scaled_direction(glm::vec3(n[0], n[1], n[2]));
        }
    }

    validate_mesh(mesh, label);  // the shared last check; should never fire here
    return mesh;
}

}  // namespace shadelab::formats
