// Steps named by meaning ("scanline y = 12 of triangle 3 of object 1"): the names' text and
// the record each points at (find_step), with a message saying what the trace holds instead.
#include <algorithm>

#include "shadelab/error.h"
#include "shadelab/step_name_text.h"
#include "shadelab/trace.h"

namespace shadelab {

std::string to_string(const StepName& n) {
    const std::string of_object = " of object " + std::to_string(n.object);
    switch (n.kind) {
        case StepName::Kind::WholeObject:
            return "object " + std::to_string(n.object);
        case StepName::Kind::MeshVertex:
            return "vertex " + std::to_string(n.vertex) + of_object;
        case StepName::Kind::MeshTriangle:
            return "triangle " + std::to_string(n.triangle) + of_object;
        case StepName::Kind::Scanline:
            return "scanline y = " + std::to_string(n.y) + " of triangle " +
                   std::to_string(n.triangle) + of_object;
        case StepName::Kind::Pixel:
            return "pixel (" + std::to_string(n.x) + ", " + std::to_string(n.y) + ")";
    }
    return "?";
}

std::string to_string(const StepName& n, Language l) {
    if (l == Language::English) return to_string(n);
    const std::string object = "物体 " + std::to_string(n.object);
    switch (n.kind) {
        case StepName::Kind::WholeObject:
            return object;
        case StepName::Kind::MeshVertex:
            return object + " の頂点 " + std::to_string(n.vertex);
        case StepName::Kind::MeshTriangle:
            return object + " の三角形 " + std::to_string(n.triangle);
        case StepName::Kind::Scanline:
            return object + " の三角形 " + std::to_string(n.triangle) +
                   " の走査線 y = " + std::to_string(n.y);
        case StepName::Kind::Pixel:
            return "画素 (" + std::to_string(n.x) + ", " + std::to_string(n.y) + ")";
    }
    return to_string(n);
}

namespace {

// The indices as runs ("0..5, 7, 9..23"), or "none".
std::string runs_text(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    std::string out;
    for (std::size_t i = 0; i < v.size();) {
        std::size_t j = i;
        while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
        out += (out.empty() ? "" : ", ") + std::to_string(v[i]);
        if (j > i) out += ".." + std::to_string(v[j]);
        i = j + 1;
    }
    return out.empty() ? "none" : out;
}

// Why a trace may lack a step: the filters it was recorded with.
std::string filters_text(const Trace& t) {
    const TraceHeader& h = t.header;
    std::string why;
    auto add = [&](const std::string& s) { why += (why.empty() ? " (recorded " : ", ") + s; };
    if (h.level < std::uint32_t(TraceLevel::Pixels))
        add("down to the " + std::string(to_string(TraceLevel(h.level))) + " level");
    if (h.region[0] > 0 || h.region[1] > 0 || h.region[2] < int(h.width) ||
        h.region[3] < int(h.height))
        add("in the region " + std::to_string(h.region[0]) + "," + std::to_string(h.region[1]) +
            " to " + std::to_string(h.region[2]) + "," + std::to_string(h.region[3]));
    if (h.object_filter != kNone) add("for object " + std::to_string(h.object_filter) + " only");
    if (h.triangle_filter != kNone)
        add("for triangle " + std::to_string(h.triangle_filter) + " only");
    if (h.truncated) add("and cut at its size limit");
    return why.empty() ? why : why + ")";
}

[[noreturn]] void missing(const Trace& t, const std::string& place, const StepName& n,
                          const std::string& why) {
    throw InputError(ErrorCode::BadReference, place,
                     to_string(n) + " is not in the trace; " + why + filters_text(t));
}

const ObjectRecord& find_object(const Trace& t, const StepName& n, const std::string& place) {
    std::vector<std::uint32_t> objects;
    for (const ObjectRecord& o : t.objects) {
        if (o.object == n.object) return o;
        objects.push_back(o.object);
    }
    missing(t, place, n, "it holds objects " + runs_text(objects));
}

}  // namespace

RecordRef find_step(const Trace& t, const StepName& n, const std::string& place) {
    using Kind = StepName::Kind;
    if (n.kind == Kind::Pixel) {
        if (n.x < 0 || n.y < 0 || std::uint32_t(n.x) >= t.header.width ||
            std::uint32_t(n.y) >= t.header.height)
            missing(t, place, n,
                    "it is outside the " + std::to_string(t.header.width) + "×" +
                        std::to_string(t.header.height) + " image");
        std::uint32_t last = kNone, decided = kNone;
        for (std::uint32_t s = 0; s < t.scanlines.size(); ++s) {
            const ScanlineRecord& sl = t.scanlines[s];
            if (sl.y != n.y || n.x < sl.first_x || n.x >= sl.first_x + sl.pixel_count) continue;
            last = sl.first_pixel + std::uint32_t(n.x - sl.first_x);
            if (t.pixels[last].flags & PixelDepthPass) decided = last;
        }
        if (last == kNone) missing(t, place, n, "no triangle drew there (or it was not traced)");
        return {RecordKind::Pixels, decided != kNone ? decided : last};
    }
    const ObjectRecord& o = find_object(t, n, place);
    if (n.kind == Kind::WholeObject)
        return {RecordKind::Objects, std::uint32_t(&o - t.objects.data())};
    if (n.kind == Kind::MeshVertex) {
        std::vector<std::uint32_t> held;
        for (std::uint32_t v = o.first_vertex; v < o.first_vertex + o.vertex_count; ++v) {
            const VertexRecord& r = t.vertices[v];
            if (r.vertex == kNone) continue;
            if (r.vertex == n.vertex) return {RecordKind::Vertices, v};
            held.push_back(r.vertex);
        }
        missing(t, place, n, "it holds vertices " + runs_text(held));
    }
    std::vector<std::uint32_t> held;
    std::uint32_t found = kNone;
    for (std::uint32_t k = o.first_triangle; k < o.first_triangle + o.triangle_count; ++k) {
        const TriangleRecord& r = t.triangles[k];
        if (r.triangle == n.triangle && found == kNone) found = k;
        held.push_back(r.triangle);
    }
    if (found == kNone) missing(t, place, n, "it holds triangles " + runs_text(held));
    if (n.kind == Kind::MeshTriangle) return {RecordKind::Triangles, found};
    // Scanline y of the triangle: in any of its parts (clipping may have cut it in several).
    std::vector<std::uint32_t> rows;
    for (std::uint32_t k = found; k < o.first_triangle + o.triangle_count; ++k) {
        const TriangleRecord& r = t.triangles[k];
        if (r.triangle != n.triangle) continue;
        if (const std::optional<std::uint32_t> s = seek_scanline(t, k, n.y))
            return {RecordKind::Scanlines, *s};
        for (std::uint32_t i = 0; i < r.scanline_count; ++i)
            rows.push_back(t.scanlines[r.first_scanline + i].y);
    }
    missing(t, place, n,
            rows.empty() ? std::string("the trace holds no scanline of that triangle")
                         : "it holds the triangle's rows " + runs_text(rows));
}

}  // namespace shadelab
