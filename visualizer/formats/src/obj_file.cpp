// OBJ meshes through tinyobjloader, with errors that name the file and the OBJ line.
// tinyobjloader parses; a light pass of our own only remembers which line holds the k-th
// `v`, `vn` and `f` record (so that a problem found after parsing can name its line), and
// checks what tinyobjloader would otherwise accept silently: a coordinate that is not a
// number (read as 0) or not finite as a float, and a face that is not a triangle (faces
// with fewer than 3 vertices are dropped by tinyobjloader without an error).
#include "shadelab/formats/obj_file.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "read_file.h"
#include "shadelab/error.h"

namespace shadelab::formats {

namespace {

constexpr std::uintmax_t kMaxObjFileBytes = 256u << 20;  // 256 MiB

// The line numbers (1-based) of the k-th record of each kind, in file order.
struct LineMap {
    std::vector<std::size_t> v;   // `v x y z` lines
    std::vector<std::size_t> vn;  // `vn x y z` lines
    std::vector<std::size_t> f;   // `f a b c` lines
};

std::string at_line(const std::string& file, std::size_t line) {
    return file + ":" + std::to_string(line);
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

// Checks the first three arguments of a `v` or `vn` record: numbers, finite as float.
void check_coordinates(std::string_view args, const char* what, const std::string& place) {
    const std::vector<std::string_view> words = split_blanks(args);
    if (words.size() < 3)
        throw InputError(ErrorCode::ParseError, place,
                         std::string(what) + " with " + std::to_string(words.size()) +
                             " coordinates, expected 3 (x y z)");
    for (int k = 0; k < 3; ++k) {
        const std::string word(words[k]);
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size())
            throw InputError(ErrorCode::ParseError, place,
                             std::string(what) +
                                 " coordinate is not a number, expected a "
                                 "decimal number, got \"" +
                                 word + "\"");
        // A coordinate beyond FLT_MAX would become inf in the float mesh: stop it here.
        if (!std::isfinite(value) || std::fabs(value) > double(FLT_MAX))
            throw InputError(ErrorCode::BadGeometry, place,
                             std::string(what) +
                                 " coordinate is not finite as a float, "
                                 "expected |x| <= 3.4e38, got " +
                                 word);
    }
}

// The light pass: records line numbers, checks coordinates and face arity.
LineMap scan_lines(const std::string& text, const std::string& file) {
    LineMap map;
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

        const std::size_t first = record.find_first_not_of(" \t");
        if (first == std::string_view::npos) continue;
        record.remove_prefix(first);
        auto is_blank = [](char c) { return c == ' ' || c == '\t'; };
        if (record.size() > 1 && record[0] == 'v' && is_blank(record[1])) {
            map.v.push_back(line);
            check_coordinates(record.substr(2), "vertex", at_line(file, line));
        } else if (record.size() > 2 && record[0] == 'v' && record[1] == 'n' &&
                   is_blank(record[2])) {
            map.vn.push_back(line);
            check_coordinates(record.substr(3), "normal", at_line(file, line));
        } else if (record.size() > 1 && record[0] == 'f' && is_blank(record[1])) {
            map.f.push_back(line);
            std::string_view corners = record.substr(2);
            corners = corners.substr(0, corners.find('#'));  // a trailing comment
            const std::size_t arity = split_blanks(corners).size();
            if (arity != 3)
                throw InputError(ErrorCode::BadGeometry, at_line(file, line),
                                 "face with " + std::to_string(arity) +
                                     " vertices; only triangles are read (triangulate on "
                                     "export)");
        }
    }
    return map;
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
        read_whole_file(file, label, "OBJ", kMaxObjFileBytes, "kMaxObjFileBytes in obj_file.cpp");

    // 1. Our light pass: line numbers, coordinates, face arity.
    const LineMap lines = scan_lines(text, label);

    // 2. tinyobjloader parses; triangulation off, since only triangles reach it.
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

    Mesh mesh;
    const std::size_t vertex_total = attrib.vertices.size() / 3;
    const std::size_t normal_total = attrib.normals.size() / 3;
    mesh.positions.reserve(vertex_total);
    for (std::size_t i = 0; i < vertex_total; ++i)
        mesh.positions.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                                    attrib.vertices[3 * i + 2]);

    // 3. Faces in file order (shapes follow the file, faces within each shape too), so the
    //    k-th face is on the k-th `f` line.
    std::vector<int> normal_of(vertex_total, -1);  // the `vn` paired with each vertex
    bool normals_usable = normal_total > 0;
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : shapes) {
        const std::vector<tinyobj::index_t>& idx = shape.mesh.indices;
        for (std::size_t k = 0; k + 2 < idx.size(); k += 3, ++face) {
            const std::string place = face < lines.f.size() ? at_line(label, lines.f[face]) : label;
            Triangle t{};
            for (int c = 0; c < 3; ++c) {
                const tinyobj::index_t corner = idx[k + std::size_t(c)];
                if (corner.vertex_index < 0 || std::size_t(corner.vertex_index) >= vertex_total)
                    throw InputError(ErrorCode::BadReference, place,
                                     "face vertex " + std::to_string(c + 1) + " refers to vertex " +
                                         (corner.vertex_index < 0
                                              ? std::string("before the first (relative index)")
                                              : std::to_string(corner.vertex_index + 1)) +
                                         ", expected 1.." + std::to_string(vertex_total) +
                                         " (the file has " + std::to_string(vertex_total) +
                                         " `v` lines)");
                if (corner.normal_index >= 0 && std::size_t(corner.normal_index) >= normal_total)
                    throw InputError(ErrorCode::BadReference, place,
                                     "face vertex " + std::to_string(c + 1) + " refers to normal " +
                                         std::to_string(corner.normal_index + 1) +
                                         ", expected 1.." + std::to_string(normal_total) +
                                         " (the file has " + std::to_string(normal_total) +
                                         " `vn` lines)");
                t[std::size_t(c)] = std::uint32_t(corner.vertex_index);
                // A vertex paired with two different normals (a hard edge) cannot keep one
                // per-vertex normal: fall back to averaging, as the lecture does.
                int& paired = normal_of[std::size_t(corner.vertex_index)];
                if (corner.normal_index < 0) {
                    normals_usable = false;
                } else if (paired < 0) {
                    paired = corner.normal_index;
                } else if (paired != corner.normal_index) {
                    const float* a = &attrib.normals[3 * std::size_t(paired)];
                    const float* b = &attrib.normals[3 * std::size_t(corner.normal_index)];
                    if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) normals_usable = false;
                }
            }
            mesh.triangles.push_back(t);
        }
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
            mesh.normals[i] = glm::vec3(n[0], n[1], n[2]);
            if (n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f)
                throw InputError(ErrorCode::BadGeometry,
                                 at_line(label, lines.vn[std::size_t(normal_of[i])]),
                                 "normal has zero length, expected a non-zero vector");
        }
    }

    validate_mesh(mesh, label);  // the shared last check; should never fire here
    return mesh;
}

}  // namespace shadelab::formats
