// The languages of the grading words (lang.h).
#include "shadelab/grading/lang.h"

namespace shadelab::exercises {

Lang lang_named(const std::string& name) {
    return name == "ja" ? Lang::Japanese : name == "ja+en" ? Lang::JapaneseEnglish : Lang::English;
}

const char* lang_name(Lang lang) {
    return lang == Lang::Japanese ? "ja" : lang == Lang::JapaneseEnglish ? "ja+en" : "en";
}

std::string words(Lang lang, const std::string& en, const std::string& ja) {
    switch (lang) {
        case Lang::English:
            return en;
        case Lang::Japanese:
            return ja;
        case Lang::JapaneseEnglish:
            return ja == en ? ja : ja + " (" + en + ")";
    }
    return en;
}

}  // namespace shadelab::exercises
