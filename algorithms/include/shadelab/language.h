// The languages of the project's words (English, Japanese, or both: the Japanese first, then
// the English) and the one way to pick a text in one of them. Numbers and notation are the
// same in every language; only the words change.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

enum class Language { English, Japanese, JapaneseEnglish };
std::string_view to_string(Language l);  // "en", "ja", "ja+en": the value of --lang
// The language named "en", "ja" or "ja+en"; nullopt for any other text.
std::optional<Language> parse_language(std::string_view name);
// The one language of a text with room for one only (a title, a heading, the words of a
// formula line): ja+en gives Japanese, the others themselves.
Language first_language(Language l);

// How ja+en shows a text whose two languages differ (a text the same in both is shown once).
enum class Joined {
    Parentheses,  // "日本語 (English)": the command line's words, the grader's messages
    Lines,        // "日本語", a newline, "English": lesson texts, the grader's feedback
    Slash,        // "日本語 / English": figure labels, the notes of formula lines
    // As Parentheses, with a leading word both share stated once and the English's own
    // parentheses dropped: "K_d 拡散反射係数" + "K_d diffuse coefficient" →
    // "K_d 拡散反射係数 (diffuse coefficient)" (the app's labels).
    SharedLead,
};

// The text in language `l`: `en` for English, `ja` for Japanese, both joined as `joined` says
// for ja+en.
std::string pick(Language l, std::string_view en, std::string_view ja,
                 Joined joined = Joined::Parentheses);

}  // namespace shadelab
