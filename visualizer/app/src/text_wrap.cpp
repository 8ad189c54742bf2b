// Line breaking that keeps numbers whole and breaks Japanese between characters.
#include "shadelab/app/text_wrap.h"

#include <algorithm>

namespace shadelab::app {

namespace {

// One code point: its bytes [begin, end) and its value.
struct CodePoint {
    std::size_t begin = 0, end = 0;
    char32_t value = 0;
};

std::vector<CodePoint> decode(std::string_view s) {
    std::vector<CodePoint> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
        char32_t v = len == 1 ? c : len == 2 ? c & 0x1F : len == 3 ? c & 0x0F : c & 0x07;
        for (std::size_t k = 1; k < len && i + k < s.size(); ++k)
            v = (v << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        const std::size_t end = std::min(s.size(), i + len);
        out.push_back({i, end, v});
        i = end;
    }
    return out;
}

// Japanese (and other wide) characters: a line may break before and after each.
bool is_wide(char32_t c) {
    return (c >= 0x2E80 && c <= 0x9FFF) || (c >= 0xF900 && c <= 0xFAFF) ||
           (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFFEF);
}
// No line starts with these (kinsoku): closing brackets, Japanese commas and stops, and the
// small kana and prolonged sound mark.
bool no_break_before(char32_t c) {
    static const char32_t kList[] = {
        U')',      U']',      U'}',      U',',      U'.',      U':',      U';',
        U'!',      U'?',      U'\u3001', U'\u3002', U'\uFF09', U'\u300D', U'\u300F',
        U'\u3011', U'\u3015', U'\uFF0C', U'\uFF0E', U'\uFF1A', U'\uFF1B', U'\uFF1F',
        U'\uFF01', U'\u30FC', U'\u3041', U'\u3043', U'\u3045', U'\u3047', U'\u3049',
        U'\u3063', U'\u3083', U'\u3085', U'\u3087', U'\u30A1', U'\u30A3', U'\u30A5',
        U'\u30A7', U'\u30A9', U'\u30C3', U'\u30E3', U'\u30E5', U'\u30E7', U'\u30FB'};
    return std::find(std::begin(kList), std::end(kList), c) != std::end(kList);
}
// No line ends with these: opening brackets.
bool no_break_after(char32_t c) {
    static const char32_t kList[] = {U'(',      U'[',      U'{',      U'\uFF08',
                                     U'\u300C', U'\u300E', U'\u3010', U'\u3014'};
    return std::find(std::begin(kList), std::end(kList), c) != std::end(kList);
}
// A word that binds to the word after it: an operator is never left at a line's end.
bool is_operator(std::string_view w) {
    static const std::string_view kOps[] = {"=", "\u00b7", "+",      "\u2212", "-",      "<",
                                            ">", "\u2264", "\u2265", "\u2192", "\u00d7", "/"};
    return std::find(std::begin(kOps), std::end(kOps), w) != std::end(kOps);
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

// The text cut into atoms: the pieces between two places where a line may break.
std::vector<std::string_view> atoms_of(std::string_view text) {
    const std::vector<CodePoint> cps = decode(text);
    std::vector<std::string_view> atoms;
    std::size_t start = 0;
    for (std::size_t i = 1; i < cps.size(); ++i) {
        const char32_t prev = cps[i - 1].value, cur = cps[i].value;
        bool can_break = false;
        if (cur == U' ') {
            can_break = false;  // spaces stay with the piece before them
        } else if (prev == U' ') {
            can_break = !is_operator(trim(text.substr(start, cps[i].begin - start)));
        } else if (is_wide(prev) || is_wide(cur)) {
            can_break = true;
        }
        if (can_break && (no_break_before(cur) || no_break_after(prev))) can_break = false;
        if (can_break) {
            atoms.push_back(text.substr(start, cps[i].begin - start));
            start = cps[i].begin;
        }
    }
    if (start < text.size()) atoms.push_back(text.substr(start));
    return atoms;
}

}  // namespace

// Linear in the text: each atom is measured once (and once without its trailing spaces), a
// line's width is the sum of its atoms', and a piece wider than the line is cut by summing
// its characters' widths, never by measuring every prefix again. (The widths of ImGui's text
// add up: CalcTextSize sums the glyphs' advances.) 100 000 characters without a break, or
// 900 000 combining marks, cost a few measurements per character, not one per pair.
std::vector<std::string> wrap_text(std::string_view text, float width, const MeasureText& measure) {
    std::vector<std::string> lines;
    std::string_view line;  // the line so far, a piece of `text` (leading spaces dropped)
    float line_width = 0;   // its width, trailing spaces included
    auto flush = [&] {
        const std::string_view t = trim(line);
        if (!t.empty()) lines.emplace_back(t);
        line = {};
        line_width = 0;
    };
    auto trim_back = [](std::string_view s) {
        while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
        return s;
    };
    for (std::string_view atom : atoms_of(text)) {
        const std::string_view word = trim_back(atom);
        const float word_width = measure(word);
        const float atom_width = word.size() == atom.size() ? word_width : measure(atom);
        if (!trim(line).empty() && line_width + word_width <= width) {
            line =
                std::string_view(line.data(), std::size_t(atom.data() + atom.size() - line.data()));
            line_width += atom_width;
            continue;
        }
        if (!trim(line).empty()) flush();
        // The atom starts a line: its leading spaces are dropped.
        std::string_view piece = atom;
        while (!piece.empty() && piece.front() == ' ') piece.remove_prefix(1);
        line = piece;
        line_width = piece.size() == atom.size() ? atom_width : measure(piece);
        const std::string_view t = trim(piece);
        if (t.empty() || (piece.size() == atom.size() ? word_width : measure(t)) <= width) continue;
        // A piece wider than the whole line: cut it between characters (at least one a line).
        std::size_t start = 0;
        float used = 0;
        for (const CodePoint& cp : decode(t)) {
            const float w = measure(t.substr(cp.begin, cp.end - cp.begin));
            if (cp.begin > start && used + w > width) {
                lines.emplace_back(t.substr(start, cp.begin - start));
                start = cp.begin;
                used = 0;
            }
            used += w;
        }
        line = piece.substr(start);  // the last part, with the piece's trailing spaces
        line_width = used + (piece.size() > t.size() ? measure(piece.substr(t.size())) : 0.0f);
    }
    flush();
    return lines;
}

}  // namespace shadelab::app
