// Fonts through fontconfig: a face with Japanese glyphs (IPAexGothic preferred) and one for
// Greek and mathematical symbols to fill gaps. Without the second face θ comes out as "?".
// The font atlas built from them at the view's scale (font_atlas.cpp).
#pragma once

#include <string>

struct ImGuiStyle;

namespace shadelab::app {

struct FontFace {
    std::string path;  // empty: not found
    int index = 0;     // face index inside a .ttc collection
    std::string family;
};

// FcFontMatch for "IPAexGothic"; when the match has no kana/kanji, any font with
// lang=ja; empty path when there is none.
FontFace find_japanese_font();
// A font covering Greek and math operators ("DejaVu Sans"), for the merge.
FontFace find_symbol_font();

struct FontFaces {
    FontFace japanese;
    FontFace symbols;
};

struct AppState;
// Rebuilds ImGui's font atlas at s.view.font_scale from `f` (the default font when neither
// face is there), sets s.japanese_font and s.font_message, and scales `base_style`'s sizes
// into the current style. Call between frames; the renderer then remakes the font texture.
// `raster_scale` > 1 draws the glyphs that many times larger and shows them scaled back
// (io.FontGlobalScale): sharp text on a screen with more pixels than points (the page's
// devicePixelRatio).
void build_font_atlas(AppState& s, const FontFaces& f, const ImGuiStyle& base_style,
                      float raster_scale = 1.0f);

}  // namespace shadelab::app
