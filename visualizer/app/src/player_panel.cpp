// What the player's panels say, as plain functions (player_panel.h) that the tests call
// without a window: the formula panel's lines, the algorithm panel's pseudocode, the
// inspector's text. The panels that draw them are in the player_*.cpp files beside this one
// (player_ui.h); the window is player_window.cpp.
#include <cstdio>
#include <string_view>
#include <utility>

#include "player_ui.h"
#include "shadelab/formula.h"
#include "shadelab/step_name_text.h"

namespace shadelab::app {

std::optional<PlayerView> parse_player_view(std::string_view name) {
    constexpr std::pair<std::string_view, PlayerView> kViews[] = {
        {"inspector", PlayerView::Inspector},
        {"parameters", PlayerView::Parameters},
        {"normals", PlayerView::Normals},
        {"lighting", PlayerView::Lighting},
        {"compare", PlayerView::Compare}};
    for (const auto& [n, v] : kViews)
        if (name == n) return v;
    return std::nullopt;
}

namespace player_ui {

Text grain_text(Grain g) {
    constexpr Text texts[kGrainCount] = {Text::GrainObject,   Text::GrainNormal,
                                         Text::GrainVertex,   Text::GrainTriangle,
                                         Text::GrainScanline, Text::GrainPixel};
    return texts[int(g)];
}

std::string step_heading(const Player& p, Language lang) {
    const Step s = p.current();
    // The step's name in one language (ja+en: Japanese; the grain's name says it in both).
    const std::string name = to_string(p.current_name(), lang);
    // The grain first, unless the name starts with it ("画素 (20, 14)", not "画素: 画素 …").
    const bool named = name.rfind(label(grain_text(s.kind), first_language(lang)), 0) == 0;
    return label(Text::StepLabel, lang) + " " + std::to_string(p.step_index()) + " / " +
           std::to_string(p.step_count() ? p.step_count() - 1 : 0) + " · " +
           (named ? name : label(grain_text(s.kind), lang) + ": " + name);
}

}  // namespace player_ui

std::vector<std::pair<bool, std::string>> formula_panel_text(const Player& p, Language lang,
                                                             const course::Concealment* hide) {
    std::vector<std::pair<bool, std::string>> out;
    if (p.empty() || p.step_count() == 0) return out;
    const std::string head = player_ui::step_heading(p, lang);
    out.emplace_back(false, hide ? course::conceal_text(head, *hide) : head);
    std::vector<DerivationLine> lines = p.formula_lines(derivation_options(lang));
    if (hide) lines = course::conceal(std::move(lines), *hide);
    for (const DerivationLine& l : lines)
        for (std::string& t : to_text({l})) out.emplace_back(l.formula.has_value(), std::move(t));
    return out;
}

std::size_t formula_focus_line(const Player& p, Language lang, const course::Concealment* hide) {
    if (p.empty() || p.step_count() == 0) return 0;
    std::vector<Formula> wanted;
    switch (p.current().kind) {
        case Grain::Pixel:
            wanted = {Formula::Span, Formula::NormalSpan, Formula::Composite, Formula::Depth};
            break;
        case Grain::Scanline:
            wanted = {Formula::EdgeXa};
            break;
        case Grain::Normal:
            wanted = {Formula::NormalAverage};
            break;
        default:
            return 1;
    }
    // The first line of the first of the wanted formulas that is there, in that order.
    // Counted on the lines as shown: what the quiz hides may change how a line wraps.
    std::vector<DerivationLine> lines = p.formula_lines(derivation_options(lang));
    if (hide) lines = course::conceal(std::move(lines), *hide);
    for (const Formula f : wanted) {
        std::size_t at = 1;  // line 0 is the step's heading
        for (const DerivationLine& l : lines) {
            if (l.formula == f) return at;
            at += to_text({l}).size();
        }
    }
    return 1;
}

void set_concealment(PlayerUi& ui, std::optional<course::Concealment> c) {
    ui.conceal = std::move(c);
    ui.formula_k = ~0ull;  // the formula panel's cached text is remade
    ui.compared_k = ~0ull;
}

const std::vector<AlgorithmLine>& algorithm_lines(ShadingMode mode) {
    using G = Grain;
    using F = Formula;
    static const std::vector<AlgorithmLine> flat = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true, "各頂点の法線（フラットでは使わない）",
         "each vertex normal (flat shading does not use it)", F::NormalAverage},
        {1,
         G::Vertex,
         true,
         "各頂点を画面へ投影 (x, y, z)",
         "each vertex projected to the screen (x, y, z)",
         {}},
        {1, G::Triangle, true, "各三角形: 面の単位法線 N、重心で一度だけ照明:",
         "each triangle: its unit normal N, lit once at its centroid:", F::LocalModel},
        {2, G::Scanline, true,
         "各走査線 y_p = y + 0.5:", "each scanline y_p = y + 0.5:", F::EdgeXa},
        {2, G::Scanline, false, "", "", F::EdgeXb},
        {3, G::Pixel, true, "各画素 x_p: I_p = I（面の値）、z_p が手前なら書く",
         "each pixel x_p: I_p = I (the face's); write it if z_p is nearer", F::Depth},
    };
    static const std::vector<AlgorithmLine> gouraud = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true,
         "各頂点 v の法線の平均:", "each vertex v: its normal, averaged:", F::NormalAverage},
        {2, G::Normal, false, "", "", F::UnitNormal},
        {1, G::Vertex, true, "各頂点を投影し、頂点で照明 (I_1, I_2, I_3):",
         "each vertex projected and lit there (I_1, I_2, I_3):", F::LocalModel},
        {1,
         G::Triangle,
         true,
         "各三角形（中間の頂点で上下に分ける）",
         "each triangle (split at its middle vertex)",
         {}},
        {2, G::Scanline, true, "各走査線 y_p（1 = 交わる 2 辺の共有頂点）:",
         "each scanline y_p (1 = the vertex both crossed edges share):", F::EdgeXa},
        {3, G::Scanline, false, "", "", F::EdgeXb},
        {3, G::Scanline, false, "", "", F::EdgeA},
        {3, G::Scanline, false, "", "", F::EdgeB},
        {3, G::Pixel, true, "各画素 x_p = x + 0.5（x_a から x_b まで）:",
         "each pixel x_p = x + 0.5 from x_a to x_b:", F::Span},
        {4, G::Pixel, false, "z_p が深度バッファより手前なら I_p を書く:",
         "write I_p if z_p is nearer than the depth buffer:", F::Depth},
    };
    static const std::vector<AlgorithmLine> phong = {
        {0, G::Object, true, "各物体について:", "for each object:", {}},
        {1, G::Normal, true,
         "各頂点 v の法線の平均:", "each vertex v: its normal, averaged:", F::NormalAverage},
        {2, G::Normal, false, "", "", F::UnitNormal},
        {1,
         G::Vertex,
         true,
         "各頂点を画面へ投影 (x, y, z)",
         "each vertex projected to the screen (x, y, z)",
         {}},
        {1,
         G::Triangle,
         true,
         "各三角形（中間の頂点で上下に分ける）",
         "each triangle (split at its middle vertex)",
         {}},
        {2, G::Scanline, true, "各走査線 y_p: 辺上の x と法線:",
         "each scanline y_p: x and the normal on the edges:", F::EdgeXa},
        {3, G::Scanline, false, "", "", F::EdgeNa},
        {3, G::Scanline, false, "", "", F::EdgeNb},
        {3, G::Pixel, true, "各画素 x_p: 法線を補間して正規化:",
         "each pixel x_p: the normal interpolated, normalised:", F::NormalSpan},
        {4, G::Pixel, false, "z_p が手前なら、画素で照明して書く:",
         "if z_p is nearer: light the pixel with N_p and write it:", F::LocalModel},
    };
    switch (mode) {
        case ShadingMode::Flat:
            return flat;
        case ShadingMode::Gouraud:
            return gouraud;
        case ShadingMode::Phong:
            return phong;
    }
    return gouraud;
}

int algorithm_current_line(ShadingMode mode, Grain g) {
    const auto& lines = algorithm_lines(mode);
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].grain == g && lines[i].runs_step) return int(i);
    return -1;
}

ShadingMode current_mode(const Player& p) {
    if (p.empty() || p.step_count() == 0) return ShadingMode::Gouraud;
    const StepPlace at = p.place();
    if (at.triangle != kNone) return ShadingMode(p.trace().triangles[at.triangle].shading);
    return ShadingMode(p.trace().objects[at.object].shading);
}

std::vector<std::string> inspector_text(const Player& p, int x, int y, Language lang,
                                        const course::Concealment* hide) {
    std::vector<std::string> out;
    if (p.empty()) return out;
    const Trace& t = p.trace();
    const bool ja = lang != Language::English;
    char head[96];
    std::snprintf(head, sizeof head, "%s (%d, %d)", ja ? "画素" : "pixel", x, y);
    out.emplace_back(head);
    const std::vector<std::uint32_t> records = p.records_at(x, y);
    if (records.empty()) {
        out.emplace_back(ja ? "記録なし: 何も描かれていない（背景）か、トレースの範囲外"
                            : "no record: nothing drawn here (background), or outside the trace");
        return out;
    }
    out.push_back(label(Text::RecordsAtPixel, lang) + ":");
    for (std::uint32_t r : records) {
        const PixelRecord& px = t.pixels[r];
        const PixelPlace at = locate_pixel(t, r);
        const TriangleRecord& tr = t.triangles[t.scanlines[at.scanline].triangle];
        const char* what = (px.flags & PixelDepthPass)   ? "written"
                           : (px.flags & PixelBeyondFar) ? "beyond far"
                                                         : "hidden";
        char line[256];
        std::snprintf(line, sizeof line,
                      "  #%u  object %u, triangle %u  z_p = %.4f  I_p = %s  %s%s", r, tr.object,
                      tr.triangle, double(px.z_p), format_rgb(px.I_p).c_str(), what,
                      (px.flags & PixelTransparent) ? " (composited)" : "");
        out.emplace_back(hide ? course::conceal_text(line, *hide) : std::string(line));
    }
    std::uint32_t decided = p.final_writer(x, y);
    if (decided == kNone) decided = records.back();
    out.emplace_back("");
    std::vector<DerivationLine> lines = derive_pixel_lines(t, decided, derivation_options(lang));
    if (hide) lines = course::conceal(std::move(lines), *hide);
    for (std::string& l : to_text(lines)) out.push_back(std::move(l));
    return out;
}

}  // namespace shadelab::app
