// The figure set's index page: one HTML file beside the figures, each shown (its PNG) with
// links to every format and the command that makes it.
#include <cstdio>
#include <map>

#include "figures_internal.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::figures {

namespace {

struct Title {
    const char* en;
    const char* ja;
};
Title title_of(Kind k, bool steps) {
    if (steps) return {"Step sequence: the scanline sweep", "ステップ列: 走査線の掃引"};
    switch (k) {
        case Kind::Scanline:
            return {"1. Scanline interpolation", "1. 走査線補間"};
        case Kind::Averaging:
            return {"2. Normal averaging", "2. 法線の平均"};
        case Kind::Reflection:
            return {"3. Lambert and Phong", "3. ランバートとフォン"};
        case Kind::Transparency:
            return {"4. Transparency K_t(β)", "4. 透過 K_t(β)"};
        case Kind::ReflectionSequence:
            return {"5. The reflection sequence", "5. 反射の順序"};
        case Kind::Shadings:
            return {"6. Flat, Gouraud, Phong", "6. フラット・グーロー・フォン"};
        case Kind::MachBands:
            return {"7. Mach bands", "7. マッハバンド"};
        case Kind::Flagship:
            return {"8. The opening picture", "8. 扉の絵"};
        case Kind::RenderingEquation:
            return {"9. The rendering equation", "9. レンダリング方程式"};
        case Kind::GouraudPhong:
            return {"10. Gouraud meets Phong", "10. グーローとフォン"};
        case Kind::Lesson:
            return {"Lesson slides: Gouraud shading on one triangle",
                    "レッスンのスライド: 1 つの三角形のグーローシェーディング"};
    }
    return {"?", "?"};
}

}  // namespace

void write_index(const std::filesystem::path& dir, const std::vector<SetEntry>& entries) {
    std::string page =
        "<!DOCTYPE html>\n<html lang=\"ja\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>ShadeLab figures / 図</title>\n<style>\n"
        "body{font-family:'IPAexGothic',sans-serif;margin:2em;color:#1a1a1f;max-width:1200px}\n"
        "section{margin:0 0 2.5em}\nh2{font-size:1.15em;border-bottom:1px solid #ccc}\n"
        ".pair{display:flex;gap:1em;flex-wrap:wrap}\n.pair "
        "figure{margin:0;flex:1;min-width:320px}\n"
        "img{width:100%;border:1px solid "
        "#ddd}\ncode{font-size:.8em;display:block;background:#f4f4f6;"
        "padding:.4em;margin:.2em 0;white-space:pre-wrap;word-break:break-all}\n"
        "figcaption a{margin-right:.8em}\n</style>\n</head>\n<body>\n"
        "<h1>ShadeLab: the figures of “4. Shading” / 「4. シェーディング」の図</h1>\n"
        "<p>Every number on a figure is a record of the render's trace. "
        "図の数値はすべてレンダリングのトレースの記録です。</p>\n";
    char timing[64];
    double total = 0;
    for (const SetEntry& e : entries) total += e.seconds;
    std::snprintf(timing, sizeof timing, "%.2f s", total);
    page += "<p>" + std::to_string(entries.size()) + " files in " + timing + ".</p>\n";
    // Group by figure (kind, or the step sequence), keeping the set's order.
    std::vector<std::string> order;
    std::map<std::string, std::vector<const SetEntry*>> groups;
    for (const SetEntry& e : entries) {
        const std::string key =
            std::string(to_string(e.request.kind)) + (e.request.steps ? "-steps" : "");
        if (!groups.count(key)) order.push_back(key);
        groups[key].push_back(&e);
    }
    for (const std::string& key : order) {
        const std::vector<const SetEntry*>& g = groups[key];
        const Title t = title_of(g.front()->request.kind, g.front()->request.steps.has_value());
        std::string heading = xml_escape(t.en) + " / " + xml_escape(t.ja);
        for (std::size_t at = heading.find("K_t"); at != std::string::npos;
             at = heading.find("K_t"))
            heading.replace(at, 3, "K<sub>t</sub>");
        page += "<section>\n<h2>" + heading + "</h2>\n<div class=\"pair\">\n";
        for (Language l : {Language::Japanese, Language::English}) {
            page += "<figure>\n";
            std::string links, commands;
            for (const SetEntry* e : g) {
                if (e->request.language != l) continue;
                const std::string name = e->request.out.filename().string();
                const std::string ext = e->request.out.extension().string();
                const std::string alt = xml_escape(l == Language::Japanese ? t.ja : t.en);
                if (e->files.size() > 1) {
                    // Numbered pages: the first two slides after the title shown, all linked.
                    links += " " + xml_escape(ext.substr(1)) + " ";
                    for (std::size_t k = 0; k < e->files.size(); ++k) {
                        const std::string f = xml_escape(e->files[k].filename().string());
                        if (ext == ".png" && (k == 1 || k == 2))
                            page += "<img src=\"" + f + "\" alt=\"" + alt + "\">\n";
                        links += "<a href=\"" + f + "\">" + std::to_string(k + 1) + "</a>";
                    }
                } else {
                    if (ext == ".png" || ext == ".gif")
                        page += "<img src=\"" + xml_escape(name) + "\" alt=\"" + alt + "\">\n";
                    links += "<a href=\"" + xml_escape(name) + "\">" + xml_escape(ext.substr(1)) +
                             "</a>";
                }
                Request shown = e->request;
                shown.out = name;
                if (shown.kind == Kind::Lesson)
                    shown.lesson = "lessons/lessons/" + shown.lesson.filename().string();
                commands += "<code>" + xml_escape(command_line(shown)) + "</code>\n";
            }
            page += "<figcaption>" +
                    std::string(l == Language::Japanese ? "日本語: " : "English: ") + links + "\n" +
                    commands + "</figcaption>\n</figure>\n";
        }
        page += "</div>\n</section>\n";
    }
    page += "</body>\n</html>\n";
    formats::write_output_file(dir / "index.html", page);
}

}  // namespace shadelab::figures
