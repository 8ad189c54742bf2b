// The UI text table (labels.h) and the language choice.
#include "shadelab/app/labels.h"

namespace shadelab::app {

std::string_view to_string(Language l) {
    switch (l) {
        case Language::JapaneseEnglish:
            return "ja+en";
        case Language::Japanese:
            return "ja";
        case Language::English:
            return "en";
    }
    return "?";
}

Language next_language(Language l) {
    switch (l) {
        case Language::JapaneseEnglish:
            return Language::Japanese;
        case Language::Japanese:
            return Language::English;
        case Language::English:
            return Language::JapaneseEnglish;
    }
    return Language::JapaneseEnglish;
}

FormulaLanguage formula_language(Language l) {
    return l == Language::English ? FormulaLanguage::English : FormulaLanguage::Japanese;
}

DerivationOptions derivation_options(Language l) {
    DerivationOptions o;
    o.language = formula_language(l);
    o.with_english = l == Language::JapaneseEnglish;
    return o;
}

namespace {

// "θ: 法線…" + "θ: normal…" → "θ: 法線… (normal…)": the shared first word once.
std::string both(std::string_view ja, std::string_view en) {
    const std::size_t space = ja.find(' ');
    if (space != std::string_view::npos && space > 0 &&
        en.substr(0, space + 1) == ja.substr(0, space + 1))
        en.remove_prefix(space + 1);
    if (en.size() >= 2 && en.front() == '(' && en.back() == ')') en = en.substr(1, en.size() - 2);
    return std::string(ja) + " (" + std::string(en) + ")";
}

}  // namespace

std::string label(Text t, Language l) {
    const TextEntry& e = kTexts[static_cast<std::size_t>(t)];
    switch (l) {
        case Language::Japanese:
            return std::string(e.ja);
        case Language::English:
            return std::string(e.en);
        case Language::JapaneseEnglish:
            if (e.ja == e.en) return std::string(e.ja);
            return both(e.ja, e.en);
    }
    return std::string(e.en);
}

std::string widget_label(Text t, Language l) {
    return label(t, l) + "##" + std::string(kTexts[static_cast<std::size_t>(t)].id);
}

Text term_description(FormulaTerm t) {
    switch (t) {
        case FormulaTerm::CosTheta:
            return Text::TermCosTheta;
        case FormulaTerm::CosAlpha:
            return Text::TermCosAlpha;
        case FormulaTerm::CosNAlpha:
            return Text::TermCosNAlpha;
        case FormulaTerm::K_r:
            return Text::TermKr;
        case FormulaTerm::L_d:
            return Text::TermDiffuse;
        case FormulaTerm::L_r:
            return Text::TermSpecular;
        case FormulaTerm::L_c:
            return Text::TermAmbient;
        case FormulaTerm::CosBeta:
            return Text::TermCosBeta;
        case FormulaTerm::K_t:
            return Text::TermKt;
        case FormulaTerm::L_p_prime:
            return Text::TermSurface;
        case FormulaTerm::L_t:
            return Text::TermTransmitted;
        case FormulaTerm::L:
            return Text::TermTotal;
    }
    return Text::TermTotal;
}

}  // namespace shadelab::app
