// The language of the command line's human-readable output: --lang ja|en|ja+en on every
// command; without it, Japanese when the locale (LC_ALL, LC_MESSAGES or LANG, the first one
// set) starts with "ja", else English. Numbers and notation are the same in every language.
#pragma once

#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "shadelab/language.h"

namespace shadelab::cli {

// The language the locale asks for: the first of LC_ALL, LC_MESSAGES, LANG that is set and
// not empty decides (as setlocale does); "ja…" is Japanese, anything else English.
inline Language locale_language() {
    for (const char* name : {"LC_ALL", "LC_MESSAGES", "LANG"}) {
        const char* v = std::getenv(name);
        if (v && *v)
            return std::string(v).rfind("ja", 0) == 0 ? Language::Japanese : Language::English;
    }
    return Language::English;
}

// The language of --lang: "ja" | "en" | "ja+en"; empty: the locale's.
inline Language chosen_language(const std::string& text) {
    return parse_language(text).value_or(locale_language());
}

// Adds --lang to a command; the value stays empty unless given.
inline CLI::Option* add_lang_option(CLI::App* cmd, std::string& lang) {
    return cmd
        ->add_option("--lang", lang,
                     "Language of the output: ja (Japanese), en (English) or ja+en (both); "
                     "default: Japanese when LANG/LC_ALL starts with ja, else English")
        ->check(CLI::IsMember({"ja", "en", "ja+en"}));
}

// Columns a UTF-8 text takes on a terminal: wide (2) for CJK and full-width forms, 1 else.
inline std::size_t display_width(const std::string& s) {
    std::size_t width = 0;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const int len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        char32_t cp = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
        for (int k = 1; k < len && i + k < s.size(); ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        const bool wide = (cp >= 0x1100 && cp <= 0x115F) || (cp >= 0x2E80 && cp <= 0xA4CF) ||
                          (cp >= 0xAC00 && cp <= 0xD7A3) || (cp >= 0xF900 && cp <= 0xFAFF) ||
                          (cp >= 0xFE30 && cp <= 0xFE4F) || (cp >= 0xFF00 && cp <= 0xFF60) ||
                          (cp >= 0xFFE0 && cp <= 0xFFE6);
        width += wide ? 2 : 1;
        i += static_cast<std::size_t>(len);
    }
    return width;
}

}  // namespace shadelab::cli
