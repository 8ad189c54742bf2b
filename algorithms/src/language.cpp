// The languages of the project's words and the picking of a text (language.h).
#include "shadelab/language.h"

namespace shadelab {

std::string_view to_string(Language l) {
    switch (l) {
        case Language::English:
            return "en";
        case Language::Japanese:
            return "ja";
        case Language::JapaneseEnglish:
            return "ja+en";
    }
    return "en";
}

std::optional<Language> parse_language(std::string_view name) {
    if (name == "en") return Language::English;
    if (name == "ja") return Language::Japanese;
    if (name == "ja+en") return Language::JapaneseEnglish;
    return std::nullopt;
}

Language first_language(Language l) {
    return l == Language::JapaneseEnglish ? Language::Japanese : l;
}

namespace {

// "θ: 法線…" + "θ: normal…" → "θ: 法線… (normal…)": the shared first word once.
std::string shared_lead(std::string_view ja, std::string_view en) {
    const std::size_t space = ja.find(' ');
    if (space != std::string_view::npos && space > 0 &&
        en.substr(0, space + 1) == ja.substr(0, space + 1))
        en.remove_prefix(space + 1);
    if (en.size() >= 2 && en.front() == '(' && en.back() == ')') en = en.substr(1, en.size() - 2);
    return std::string(ja) + " (" + std::string(en) + ")";
}

}  // namespace

std::string pick(Language l, std::string_view en, std::string_view ja, Joined joined) {
    switch (l) {
        case Language::English:
            return std::string(en);
        case Language::Japanese:
            return std::string(ja);
        case Language::JapaneseEnglish:
            if (ja == en) return std::string(ja);
            switch (joined) {
                case Joined::Parentheses:
                    return std::string(ja) + " (" + std::string(en) + ")";
                case Joined::Lines:
                    return std::string(ja) + "\n" + std::string(en);
                case Joined::Slash:
                    return std::string(ja) + " / " + std::string(en);
                case Joined::SharedLead:
                    return shared_lead(ja, en);
            }
    }
    return std::string(en);
}

}  // namespace shadelab
