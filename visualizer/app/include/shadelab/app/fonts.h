// Fonts through fontconfig: a face with Japanese glyphs (IPAexGothic preferred) and one for
// Greek and mathematical symbols to fill gaps. Without the second face θ comes out as "?".
#pragma once

#include <string>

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

}  // namespace shadelab::app
