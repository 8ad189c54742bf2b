// `shadelab scene check FILE`: loads a scene file (docs/scene-format.md) and prints what was
// read, so that a lecturer sees every value the rasterizer will use before rendering.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "lang.h"
#include "shadelab/formats/display_text.h"
#include "shadelab/formats/scene_file.h"
#include "shadelab/scene.h"

namespace shadelab::cli {

namespace {

// A name from the file as the summary shows it: control characters escaped (a name must
// not move the terminal's cursor or clear the screen), at most 60 characters.
std::string shown(const std::string& name) {
    return formats::display_text(name);
}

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
        for (std::size_t c = 0; c < header.size(); ++c) width[c] = display_width(header[c]);
        for (const auto& row : rows)
            for (std::size_t c = 0; c < row.size(); ++c)
                width[c] = std::max(width[c], display_width(row[c]));
        auto line = [&](const std::vector<std::string>& cells) {
            std::string out = "  ";
            for (std::size_t c = 0; c < cells.size(); ++c) {
                const std::string pad(width[c] - display_width(cells[c]), ' ');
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

std::string ambient_text(const Material& m, Language l) {
    if (m.ambient == AmbientMode::Fraction)
        return pick(l, "fraction", "割合") + " " + num(m.ambient_fraction);
    return pick(l, "constant", "定数") + " " + vec(m.ambient_constant);
}

std::string transparency_text(const Material& m, Language l) {
    if (!m.transparent) return pick(l, "opaque", "不透明");
    return "K_0 " + num(m.K_0) + ", K_1 " + num(m.K_1) + ", p " + num(m.p);
}

// The summary's row labels, padded to one column (display width, for Japanese).
std::string row_label(Language l, const std::string& en, const std::string& ja) {
    const std::string text = pick(l, en, ja);
    const std::size_t w = display_width(text);
    const std::size_t column = l == Language::English ? 10 : l == Language::Japanese ? 14 : 26;
    return "  " + text + std::string(w < column ? column - w : 1, ' ') + " ";
}

void print_summary(const Scene& scene, const std::string& file, Language l) {
    const Camera& c = scene.camera;
    const bool en = l == Language::English;
    // Counts: "3 objects" in English, "物体 3" in Japanese.
    auto counted = [&](std::size_t n, const std::string& noun, const std::string& ja,
                       const std::string& plural = "") {
        return en ? count(n, noun, plural) : ja + " " + std::to_string(n);
    };
    std::printf("%s: ok\n\n", shown(file).c_str());
    std::printf("%s%s\n", row_label(l, "scene", "シーン").c_str(), shown(scene.name).c_str());
    std::printf(en ? "%s%d x %d pixels, background %s\n" : "%s%d x %d 画素, 背景 %s\n",
                row_label(l, "image", "画像").c_str(), scene.width, scene.height,
                vec(scene.background).c_str());
    std::printf(en ? "%s%s, vertex normals: %s\n" : "%s%s, 頂点法線: %s\n",
                row_label(l, "shading", "シェーディング").c_str(),
                std::string(to_string(scene.shading)).c_str(),
                std::string(to_string(scene.normal_weighting)).c_str());
    const std::string camera = row_label(l, "camera", "カメラ");
    if (c.projection == Projection::Perspective)
        std::printf(en ? "%sperspective, fov_y %s deg, near %s, far %s\n"
                       : "%s透視投影, fov_y %s 度, near %s, far %s\n",
                    camera.c_str(), num(c.fov_y_degrees).c_str(), num(c.near).c_str(),
                    num(c.far).c_str());
    else
        std::printf(en ? "%sorthographic, height %s, near %s, far %s\n"
                       : "%s平行投影, 高さ %s, near %s, far %s\n",
                    camera.c_str(), num(c.ortho_height).c_str(), num(c.near).c_str(),
                    num(c.far).c_str());
    std::printf(en ? "%seye %s, target %s, up %s\n" : "%s視点 eye %s, 注視点 target %s, 上 up %s\n",
                std::string(display_width(camera), ' ').c_str(), vec(c.eye).c_str(),
                vec(c.target).c_str(), vec(c.up).c_str());
    std::printf("%s%s, %s, %s, %s, %s\n", row_label(l, "totals", "合計").c_str(),
                counted(scene.objects.size(), "object", "物体").c_str(),
                counted(triangle_count(scene), "triangle", "三角形").c_str(),
                counted(vertex_count(scene), "vertex", "頂点", "vertices").c_str(),
                counted(scene.lights.size(), "light", "光源").c_str(),
                counted(scene.materials.size(), "material", "材質").c_str());

    std::printf("\n%s\n", pick(l, "objects", "物体").c_str());
    Table objects{
        {"#", pick(l, "name", "名前"), pick(l, "type", "種類"), pick(l, "triangles", "三角形"),
         pick(l, "vertices", "頂点"), pick(l, "material", "材質"),
         pick(l, "shading", "シェーディング"), pick(l, "normals", "法線")},
        {true, false, false, true, true, false, false, false},
        {}};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        std::string type(to_string(o.kind));
        if (!o.source.empty()) type += " " + shown(o.source);
        objects.rows.push_back(
            {std::to_string(i), shown(o.name), type, std::to_string(o.mesh.triangles.size()),
             std::to_string(o.mesh.positions.size()), shown(scene.materials[o.material].name),
             std::string(to_string(shading_of(scene, o))) +
                 (o.shading ? " (" + pick(l, "own", "個別") + ")" : ""),
             o.mesh.normals.empty() ? pick(l, "averaged", "平均") : pick(l, "explicit", "指定")});
    }
    objects.print();

    std::printf("\n%s\n", pick(l, "lights", "光源").c_str());
    if (scene.lights.empty()) {
        std::printf("  (%s)\n",
                    pick(l, "none: only ambient light, and the fraction rule gives zero",
                         "なし: 環境光だけで、割合による環境光は 0")
                        .c_str());
    } else {
        Table lights{
            {"#", pick(l, "name", "名前"), pick(l, "type", "種類"),
             pick(l, "position / direction", "位置 / 方向"), "L_p", pick(l, "shadows", "影")},
            {true, false, false, false, false, false},
            {}};
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const Light& li = scene.lights[i];
            const bool point = li.type == LightType::Point;
            lights.rows.push_back(
                {std::to_string(i), shown(li.name),
                 point ? pick(l, "point", "点光源") : pick(l, "directional", "平行光源"),
                 point ? pick(l, "at ", "位置 ") + vec(li.position)
                       : pick(l, "towards ", "方向 ") + vec(li.direction),
                 vec(li.L_p), li.shadows ? pick(l, "yes", "あり") : pick(l, "no", "なし")});
        }
        lights.print();
    }

    std::printf("\n%s\n", pick(l, "materials", "材質").c_str());
    Table materials{{"#", pick(l, "name", "名前"), "K_d", "K_r", "n", pick(l, "ambient", "環境光"),
                     pick(l, "transparency", "透過")},
                    {true, false, false, false, true, false, false},
                    {}};
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        materials.rows.push_back({std::to_string(i), shown(m.name), vec(m.K_d), specular_text(m),
                                  num(m.n), ambient_text(m, l), transparency_text(m, l)});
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
    auto lang = std::make_shared<std::string>();
    check->add_option("FILE", *file, "Scene file (.json)")->required();
    add_lang_option(check, *lang);
    check->callback([file, lang] {
        // Errors are InputError; main.cpp prints them as "shadelab: FILE: place: problem".
        const Scene loaded = formats::load_scene(*file);
        print_summary(loaded, *file, chosen_language(*lang));
    });
}

}  // namespace shadelab::cli
