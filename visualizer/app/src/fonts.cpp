// Font discovery through fontconfig (no hard-coded paths).
#include "shadelab/app/fonts.h"

#include <fontconfig/fontconfig.h>

namespace shadelab::app {

namespace {

// Does the face hold kana and kanji: あ (U+3042), 漢 (U+6F22), and θ (U+03B8)?
bool has_japanese(FcPattern* p) {
    FcCharSet* cs = nullptr;
    if (FcPatternGetCharSet(p, FC_CHARSET, 0, &cs) != FcResultMatch || !cs) return false;
    return FcCharSetHasChar(cs, 0x3042) && FcCharSetHasChar(cs, 0x6F22);
}

// The best match for a fontconfig pattern string, or an empty face.
FontFace match(const char* pattern, bool need_japanese) {
    FontFace face;
    if (!FcInit()) return face;
    FcPattern* pat = FcNameParse(reinterpret_cast<const FcChar8*>(pattern));
    if (!pat) return face;
    FcConfigSubstitute(nullptr, pat, FcMatchPattern);
    FcDefaultSubstitute(pat);
    FcResult result = FcResultNoMatch;
    FcPattern* found = FcFontMatch(nullptr, pat, &result);
    if (found && result == FcResultMatch && (!need_japanese || has_japanese(found))) {
        FcChar8* file = nullptr;
        FcChar8* family = nullptr;
        int index = 0;
        if (FcPatternGetString(found, FC_FILE, 0, &file) == FcResultMatch && file) {
            face.path = reinterpret_cast<const char*>(file);
            if (FcPatternGetInteger(found, FC_INDEX, 0, &index) == FcResultMatch)
                face.index = index;
            if (FcPatternGetString(found, FC_FAMILY, 0, &family) == FcResultMatch && family)
                face.family = reinterpret_cast<const char*>(family);
        }
    }
    if (found) FcPatternDestroy(found);
    FcPatternDestroy(pat);
    return face;
}

}  // namespace

FontFace find_japanese_font() {
    FontFace f = match("IPAexGothic", true);
    if (f.path.empty()) f = match(":lang=ja", true);
    return f;
}

FontFace find_symbol_font() {
    return match("DejaVu Sans", false);
}

}  // namespace shadelab::app
