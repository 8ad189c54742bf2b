// The font atlas at the view's font scale (fonts.h): the Japanese face with its Greek and
// mathematical symbols merged, then a symbol face to fill the gaps; the style's sizes scaled
// with the text. Both frame loops (app.cpp on SDL2, app_web.cpp in the browser) and the
// tests' headless frames build it alike.
#include <cmath>

#include <imgui.h>

#include "shadelab/app/app.h"
#include "shadelab/app/fonts.h"

namespace shadelab::app {

namespace {

// Greek, punctuation (– “ ”), super/subscripts, arrows and math operators (− ≤ Σ):
// not in ImGui's Japanese range (without them θ comes out as "?").
const ImWchar kSymbolRanges[] = {
    0x0020, 0x00FF,  // Basic Latin + Latin-1 (· ° ×)
    0x0370, 0x03FF,  // Greek
    0x2000, 0x206F,  // General punctuation
    0x2070, 0x209F,  // Superscripts and subscripts
    0x2190, 0x22FF,  // Arrows, mathematical operators
    0,
};

}  // namespace

void build_font_atlas(AppState& s, const FontFaces& f, const ImGuiStyle& base_style,
                      float raster_scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float px = std::round(kBaseFontPixels * s.view.font_scale * raster_scale);
    ImFontConfig cfg;
    cfg.OversampleH = 1;  // the Japanese range is large; the size is big enough without
    cfg.OversampleV = 1;
    cfg.PixelSnapH = true;
    bool have_base = false;
    if (!f.japanese.path.empty()) {
        cfg.FontNo = f.japanese.index;
        have_base = io.Fonts->AddFontFromFileTTF(f.japanese.path.c_str(), px, &cfg,
                                                 io.Fonts->GetGlyphRangesJapanese()) != nullptr;
        if (have_base) {
            cfg.MergeMode = true;  // the same face again, for its Greek and math glyphs
            io.Fonts->AddFontFromFileTTF(f.japanese.path.c_str(), px, &cfg, kSymbolRanges);
        }
    }
    s.japanese_font = have_base;
    if (!f.symbols.path.empty()) {
        // Fills what the first face lacks (the first face that has a glyph wins).
        cfg.FontNo = f.symbols.index;
        cfg.MergeMode = have_base;
        if (io.Fonts->AddFontFromFileTTF(f.symbols.path.c_str(), px, &cfg, kSymbolRanges))
            have_base = true;
    }
    if (!have_base) {
        ImFontConfig def;
        def.SizePixels = px;
        io.Fonts->AddFontDefault(&def);
    }
    io.FontGlobalScale = 1.0f / raster_scale;
    io.Fonts->Build();
    s.font_message = s.japanese_font ? "" : label(Text::FontMissing, Language::English);
    // Scale paddings and spacings with the text.
    ImGuiStyle& style = ImGui::GetStyle();
    style = base_style;
    style.ScaleAllSizes(s.view.font_scale);
    s.fonts_dirty = false;
}

}  // namespace shadelab::app
