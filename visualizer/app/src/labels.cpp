// The UI text table (labels.h) and the language choice.
#include "shadelab/app/labels.h"

namespace shadelab::app {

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

DerivationOptions derivation_options(Language l) {
    DerivationOptions o;
    o.language = l;
    return o;
}

std::string label(Text t, Language l) {
    const TextEntry& e = kTexts[static_cast<std::size_t>(t)];
    return pick(l, e.en, e.ja, Joined::SharedLead);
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
