// Names and counts for the scene model.
#include "shadelab/scene.h"

namespace shadelab {

std::string_view to_string(ShadingMode m) {
    switch (m) {
        case ShadingMode::Flat:
            return "flat";
        case ShadingMode::Gouraud:
            return "gouraud";
        case ShadingMode::Phong:
            return "phong";
    }
    return "?";
}

std::string_view to_string(ObjectKind k) {
    switch (k) {
        case ObjectKind::Sphere:
            return "sphere";
        case ObjectKind::Plane:
            return "plane";
        case ObjectKind::ObjFile:
            return "obj";
        case ObjectKind::Triangles:
            return "triangles";
    }
    return "?";
}

std::size_t triangle_count(const Scene& s) {
    std::size_t n = 0;
    for (const Object& o : s.objects) n += o.mesh.triangles.size();
    return n;
}

std::size_t vertex_count(const Scene& s) {
    std::size_t n = 0;
    for (const Object& o : s.objects) n += o.mesh.positions.size();
    return n;
}

}  // namespace shadelab
