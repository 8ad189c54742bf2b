// `shadelab scene check FILE`: loads a scene file (docs/scene-format.md) and prints what was
// read, so that a lecturer sees every value the rasterizer will use before rendering.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/scene.h"

namespace shadelab::cli {

namespace {

std::string num(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", double(v));
    return buffer;
}

// "1 light", "2 lights".
std::string count(std::size_t n, const std::string& noun, const std::string& plural = "") {
    return std::to_string(n) + " " + (n == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

std::string vec(glm::vec3 v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

// A table printed with aligned columns; columns listed in `right` are right-aligned.
struct Table {
    std::vector<std::string> header;
    std::vector<bool> right;
    std::vector<std::vector<std::string>> rows;

    void print() const {
        std::vector<std::size_t> width(header.size(), 0);
        for (std::size_t c = 0; c < header.size(); ++c) width[c] = header[c].size();
        for (const auto& row : rows)
            for (std::size_t c = 0; c < row.size(); ++c)
                width[c] = std::max(width[c], row[c].size());
        auto line = [&](const std::vector<std::string>& cells) {
            std::string out = "  ";
            for (std::size_t c = 0; c < cells.size(); ++c) {
                const std::string pad(width[c] - cells[c].size(), ' ');
                const bool last = c + 1 == cells.size();
                out += right[c] ? pad + cells[c] : cells[c] + (last ? "" : pad);
                if (!last) out += "  ";
            }
            std::printf("%s\n", out.c_str());
        };
        line(header);
        for (const auto& row : rows) line(row);
    }
};

std::string specular_text(const Material& m) {
    return std::string(to_string(m.specular)) + " " + vec(m.K_r);
}

std::string ambient_text(const Material& m) {
    if (m.ambient == AmbientMode::Fraction) return "fraction " + num(m.ambient_fraction);
    return "constant " + vec(m.ambient_constant);
}

std::string transparency_text(const Material& m) {
    if (!m.transparent) return "opaque";
    return "K_0 " + num(m.K_0) + ", K_1 " + num(m.K_1) + ", p " + num(m.p);
}

void print_summary(const Scene& scene, const std::string& file) {
    const Camera& c = scene.camera;
    std::printf("%s: ok\n\n", file.c_str());
    std::printf("  scene      %s\n", scene.name.c_str());
    std::printf("  image      %d x %d pixels, background %s\n", scene.width, scene.height,
                vec(scene.background).c_str());
    std::printf("  shading    %s, vertex normals: %s\n",
                std::string(to_string(scene.shading)).c_str(),
                std::string(to_string(scene.normal_weighting)).c_str());
    if (c.projection == Projection::Perspective)
        std::printf("  camera     perspective, fov_y %s deg, near %s, far %s\n",
                    num(c.fov_y_degrees).c_str(), num(c.near).c_str(), num(c.far).c_str());
    else
        std::printf("  camera     orthographic, height %s, near %s, far %s\n",
                    num(c.ortho_height).c_str(), num(c.near).c_str(), num(c.far).c_str());
    std::printf("             eye %s, target %s, up %s\n", vec(c.eye).c_str(),
                vec(c.target).c_str(), vec(c.up).c_str());
    std::printf("  totals     %s, %s, %s, %s, %s\n", count(scene.objects.size(), "object").c_str(),
                count(triangle_count(scene), "triangle").c_str(),
                count(vertex_count(scene), "vertex", "vertices").c_str(),
                count(scene.lights.size(), "light").c_str(),
                count(scene.materials.size(), "material").c_str());

    std::printf("\nobjects\n");
    Table objects{{"#", "name", "type", "triangles", "vertices", "material", "shading", "normals"},
                  {true, false, false, true, true, false, false, false},
                  {}};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        std::string type(to_string(o.kind));
        if (!o.source.empty()) type += " " + o.source;
        objects.rows.push_back(
            {std::to_string(i), o.name, type, std::to_string(o.mesh.triangles.size()),
             std::to_string(o.mesh.positions.size()), scene.materials[o.material].name,
             std::string(to_string(shading_of(scene, o))) + (o.shading ? " (own)" : ""),
             o.mesh.normals.empty() ? "averaged" : "explicit"});
    }
    objects.print();

    std::printf("\nlights\n");
    if (scene.lights.empty()) {
        std::printf("  (none: only ambient light, and the fraction rule gives zero)\n");
    } else {
        Table lights{{"#", "name", "type", "position / direction", "L_p", "shadows"},
                     {true, false, false, false, false, false},
                     {}};
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& l = scene.lights[i];
            const bool point = l.type == LightType::Point;
            lights.rows.push_back({std::to_string(i), l.name, point ? "point" : "directional",
                                   point ? "at " + vec(l.position) : "towards " + vec(l.direction),
                                   vec(l.L_p), l.shadows ? "yes" : "no"});
        }
        lights.print();
    }

    std::printf("\nmaterials\n");
    Table materials{{"#", "name", "K_d", "K_r", "n", "ambient", "transparency"},
                    {true, false, false, false, true, false, false},
                    {}};
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        materials.rows.push_back({std::to_string(i), m.name, vec(m.K_d), specular_text(m), num(m.n),
                                  ambient_text(m), transparency_text(m)});
    }
    materials.print();
}

}  // namespace

void add_scene_command(CLI::App& app) {
    CLI::App* scene = app.add_subcommand("scene", "Work with scene files (docs/scene-format.md)");
    scene->require_subcommand(1);

    CLI::App* check = scene->add_subcommand(
        "check", "Validate a scene file and print a summary of everything it defines");
    // The option's storage must outlive add_scene_command: CLI11 parses later.
    auto file = std::make_shared<std::string>();
    check->add_option("FILE", *file, "Scene file (.json)")->required();
    check->callback([file] {
        // Errors are InputError; main.cpp prints them as "shadelab: FILE: place: problem".
        const Scene loaded = formats::load_scene(*file);
        print_summary(loaded, *file);
    });
}

}  // namespace shadelab::cli
