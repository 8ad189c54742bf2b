// What an open question hides (shadelab/course/concealment.h): the default hidden and given
// lines of each quantity, the answer's telltales, and the derivation lines and printed text
// with the hidden values replaced by "?".
#include "shadelab/course/concealment.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "question_internal.h"

namespace shadelab::course {

namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool number_char(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.';
}
bool word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// Where `tell` occurs in `text` as a whole token (not inside a longer number or name), from
// `from`; npos when it does not.
std::size_t find_token(std::string_view text, std::string_view tell, std::size_t from = 0) {
    if (tell.empty()) return std::string_view::npos;
    for (std::size_t at = text.find(tell, from); at != std::string_view::npos;
         at = text.find(tell, at + 1)) {
        const bool head_word = word_char(tell.front());
        const bool tail_word = word_char(tell.back());
        const bool before_ok = at == 0 || !head_word || !word_char(text[at - 1]) ||
                               (text[at - 1] == '.' && !number_char(tell.front()));
        const std::size_t end = at + tell.size();
        const bool after_ok =
            end >= text.size() || !tail_word ||
            !(std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_' ||
              (text[end] == '.' && end + 1 < text.size() &&
               std::isdigit(static_cast<unsigned char>(text[end + 1]))));
        // A number is not found inside a longer one ("0.860" in "10.860" or in "−0.860" is a
        // different value only for the first; a sign does not make another magnitude).
        const bool digits_before = at > 0 && number_char(text[at - 1]) && number_char(tell.front());
        if (before_ok && after_ok && !digits_before) return at;
    }
    return std::string_view::npos;
}

// A number's telltales. A small whole number (0 to 9) or a value that rounds to 0 would be
// found everywhere (object 0, 4 faces, 0.000): its lines are hidden by name alone.
void add_number(std::vector<std::string>& out, double v, const std::string& typed) {
    const double rounded = std::round(v);
    if (std::abs(v - rounded) < 1e-9) {
        if (std::abs(v) >= 10.0) out.push_back(std::to_string(static_cast<long long>(rounded)));
        return;
    }
    if (std::abs(v) < 0.0005) return;
    out.push_back(num(v, 3));
    out.push_back(num(v, 4));
    out.push_back(typed);  // as `lesson answer` would type it
}

// The roles 1, 2, 3 of a scanline's vertices in a statement, replaced by "?".
std::string conceal_roles(std::string text) {
    // "… (row 14, upper half: 1 = v2 (…), 2 = v0 (…), 3 = v1 (…))"
    const std::size_t all = text.find(": 1 = ");
    if (all != std::string::npos && text.find("2 = ", all) != std::string::npos)
        return text.substr(0, all) + ": 1, 2, 3 = ?" + (text.back() == ')' ? ")" : "");
    // "vertex 1 = v2 (top)", "頂点 1 = v2 (上)"
    for (const std::string head : {"vertex ", "頂点 "}) {
        const std::size_t lead = text.find_first_not_of(' ');
        if (lead == std::string::npos || text.compare(lead, head.size(), head) != 0) continue;
        const std::size_t digit = lead + head.size();
        if (digit + 4 > text.size() || !std::isdigit(static_cast<unsigned char>(text[digit])) ||
            text.compare(digit + 1, 3, " = ") != 0)
            continue;
        text[digit] = '?';
        const std::size_t where = text.rfind(" (");
        if (where != std::string::npos && where > digit) text.resize(where);
        return text;
    }
    return text;
}

std::string conceal_shadow(std::string text) {
    for (const std::string head : {", shadow: ", ", 影: "}) {
        const std::size_t at = text.find(head);
        if (at != std::string::npos) return text.substr(0, at + head.size()) + "?";
    }
    return text;
}

std::string printed(const DerivationLine& l) {
    std::string out;
    for (const std::string& s : to_text({l})) out += s + "\n";
    return out;
}

}  // namespace

std::vector<std::string> default_hidden(Quantity q) {
    switch (q) {
        case Quantity::I_p:  // a Phong pixel's L, a glass pixel's L_t: by their value
            return {"I_p"};
        case Quantity::cos_theta:
            return {"cos θ"};
        case Quantity::cos_alpha:
            return {"cos α"};
        case Quantity::cos_n_alpha:
            return {"cos^n α"};
        case Quantity::L_d:
            return {"L_d"};
        case Quantity::L_r:
            return {"L_r"};
        case Quantity::L_c:
            return {"L_c"};
        case Quantity::K_t:
            return {"K_t"};
        case Quantity::L_t:
            return {"L_t"};
        case Quantity::x_a:
            return {"x_a"};
        case Quantity::x_b:
            return {"x_b"};
        case Quantity::I_a:
            return {"I_a"};
        case Quantity::I_b:
            return {"I_b"};
        case Quantity::I_vertex:
            return {"I", "L"};
        case Quantity::m:
        case Quantity::N_v:
            return {"N_v", "N"};
        default:
            return {};
    }
}

std::vector<std::string> default_given(Quantity q) {
    switch (q) {
        case Quantity::I_p:
            return {"x_a", "x_b", "I_a", "I_b", "N_p"};
        case Quantity::L_d:
        case Quantity::L_r:
            return {"cos θ", "cos α", "cos^n α"};
        case Quantity::L_c:
            return {"L_d", "L_r"};
        case Quantity::L_t:
            return {"K_t"};
        case Quantity::I_a:
        case Quantity::I_b:
            return {"x_a", "x_b"};
        default:
            return {};
    }
}

Concealment concealment_of(const QuestionInstance& q) {
    Concealment c;
    c.hidden = q.question.hidden ? *q.question.hidden : default_hidden(q.question.quantity);
    c.given = q.question.given ? *q.question.given : default_given(q.question.quantity);
    switch (q.question.quantity) {
        case Quantity::lighting_evaluations:
        case Quantity::costliest_mode:
            c.counts = true;
            break;
        case Quantity::vertex_1:
        case Quantity::vertex_2:
        case Quantity::vertex_3:
            c.roles = true;
            break;
        case Quantity::in_shadow:
            c.shadow = true;
            break;
        default:
            break;
    }
    switch (q.question.kind) {
        case QuestionKind::Number:
            add_number(c.telltales, q.expected, answer_text(q));
            break;
        case QuestionKind::Choice:
            if (c.roles) {
                const char role = q.question.quantity == Quantity::vertex_1   ? '1'
                                  : q.question.quantity == Quantity::vertex_2 ? '2'
                                                                              : '3';
                const std::string& id = q.choices[q.correct_choice].id;
                c.telltales = {std::string(1, role) + " = " + id, std::string(1, role) + ": " + id};
            } else if (c.counts) {
                for (std::uint64_t n : q.mode_counts) c.telltales.push_back(std::to_string(n));
            } else if (c.shadow) {
                c.telltales = {"IN SHADOW", "影の中（", "lit (the shadow", "照らされている（"};
            } else if (q.question.quantity == Quantity::transparent_end) {
                c.telltales = {"K_t(β = 0°) ="};  // the rule's numbers (its reason)
            }
            break;
        case QuestionKind::Pixel:
            c.telltales = {"(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ")",
                           std::to_string(q.x) + "," + std::to_string(q.y)};
            break;
    }
    return c;
}

std::string asked_symbol(Quantity q) {
    switch (q) {
        case Quantity::cos_theta:
            return "cos θ";
        case Quantity::cos_alpha:
            return "cos α";
        case Quantity::cos_n_alpha:
            return "cos^n α";
        case Quantity::I_vertex:
            return "I";
        case Quantity::model_L_d:
            return "L_d";
        case Quantity::model_L_r:
            return "L_r";
        case Quantity::model_L_c:
            return "L_c";
        case Quantity::model_K_t:
            return "K_t";
        case Quantity::model_L:
            return "L";
        default:
            return std::string(to_string(q));
    }
}

namespace {

bool ascii_word(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Skips spaces (ASCII and the ideographic space U+3000) from `at`.
std::size_t skip_spaces(std::string_view t, std::size_t at) {
    for (;;) {
        if (at < t.size() && t[at] == ' ') {
            ++at;
        } else if (t.compare(at, 3, "\u3000") == 0) {
            at += 3;
        } else {
            return at;
        }
    }
}

// A connector of an equation chain at `at`: its length, or 0.
std::size_t connector(std::string_view t, std::size_t at) {
    for (std::string_view c : {"=", "\uFF1D", "\u2248", "\u306F", "\u3082", "\u304C"})
        if (t.compare(at, c.size(), c) == 0) return c.size();
    return 0;
}

// A term of the chain at `at`: a number (its value in `value`) or a symbol (letters, digits,
// _ and ^, an optional prime); its length, 0 when neither.
std::size_t term(std::string_view t, std::size_t at, std::optional<double>& value) {
    value.reset();
    std::size_t i = at;
    std::string number;
    if (t.compare(i, 3, "\u2212") == 0)
        number = "-", i += 3;
    else if (i < t.size() && t[i] == '-')
        number = "-", ++i;
    std::size_t digits = i;
    while (digits < t.size() && (std::isdigit(static_cast<unsigned char>(t[digits])) ||
                                 (t[digits] == '.' && digits + 1 < t.size() &&
                                  std::isdigit(static_cast<unsigned char>(t[digits + 1])))))
        ++digits;
    if (digits > i && (digits >= t.size() || !ascii_word(t[digits]))) {
        number += std::string(t.substr(i, digits - i));
        value = std::strtod(number.c_str(), nullptr);
        return digits - at;
    }
    std::size_t j = at;
    while (j < t.size() && (ascii_word(t[j]) || t[j] == '^')) ++j;
    if (j == at) return 0;
    if (j < t.size() && t[j] == '\'') ++j;
    return j - at;
}

// The decimals a number is written with ("0.50": 2).
int decimals(std::string_view number) {
    const std::size_t dot = number.find('.');
    return dot == std::string_view::npos ? 0 : int(number.size() - dot - 1);
}

}  // namespace

std::optional<std::string> statement_in(std::string_view text, const QuestionInstance& q) {
    if (q.question.kind != QuestionKind::Number) return std::nullopt;
    const std::string symbol = asked_symbol(q.question.quantity);
    const double tolerance = std::max(double(q.question.tolerance), 1e-9);
    for (std::size_t at = text.find(symbol); at != std::string_view::npos;
         at = text.find(symbol, at + 1)) {
        const std::size_t end = at + symbol.size();
        if ((at > 0 && ascii_word(text[at - 1])) || (end < text.size() && ascii_word(text[end])))
            continue;
        // Along the chain: connector, term, connector, term, … until a number or a break.
        std::size_t i = end;
        for (int links = 0; links < 8; ++links) {
            i = skip_spaces(text, i);
            const std::size_t c = connector(text, i);
            if (c == 0) break;
            i = skip_spaces(text, i + c);
            std::optional<double> value;
            const std::size_t n = term(text, i, value);
            if (n == 0) break;
            if (value) {
                // A coefficient ("L_c = 0.1 K_d", "0.5 · L_p") is not the value: after it comes
                // a symbol (one letter, or a name with _ or ^), a bracket or a product sign.
                const std::size_t next = skip_spaces(text, i + n);
                std::size_t word = next;
                while (word < text.size() && (ascii_word(text[word]) || text[word] == '^')) ++word;
                const std::string_view after = text.substr(next, word - next);
                const bool a_symbol =
                    !after.empty() && std::isalpha(static_cast<unsigned char>(after[0])) &&
                    (after.size() == 1 || after.find_first_of("_^") != std::string_view::npos);
                if (a_symbol || (next < text.size() && text[next] == '(') ||
                    text.compare(next, 2, "\u00B7") == 0 || text.compare(next, 2, "\u00D7") == 0)
                    break;
                // Within the tolerance, or within the rounding of a decimal as written
                // ("0.83" for 0.829); a whole number only within the tolerance ("1" is not
                // 0.95).
                const int places = decimals(text.substr(i, n));
                const double written = places > 0 ? std::pow(10.0, -places) / 2 : 0.0;
                if (std::abs(*value - q.expected) <= std::max(tolerance, written))
                    return std::string(text.substr(at, i + n - at));
                break;
            }
            i += n;
        }
    }
    // A count of faces, said in words.
    const double rounded = std::round(q.expected);
    if (q.question.quantity == Quantity::m && std::abs(q.expected - rounded) < 1e-9 &&
        rounded >= 0 && rounded <= 9) {
        static const char* const kWords[] = {"zero", "one", "two",   "three", "four",
                                             "five", "six", "seven", "eight", "nine"};
        static const char* const kKanji[] = {"零", "一", "二", "三", "四",
                                             "五", "六", "七", "八", "九"};
        const int v = int(rounded);
        std::string lower(text);
        for (char& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        const std::string word = kWords[v];
        for (std::size_t at = lower.find(word); at != std::string::npos;
             at = lower.find(word, at + 1))
            if ((at == 0 || !ascii_word(lower[at - 1])) &&
                (at + word.size() >= lower.size() || !ascii_word(lower[at + word.size()])))
                return std::string(text.substr(at, word.size()));
        for (const std::string& digit : {std::to_string(v), std::string(kKanji[v])})
            for (const char* counter : {"つ", "個", "面", "枚", "本"})
                for (const char* gap : {"", " "}) {
                    const std::string said = digit + gap + counter;
                    const std::size_t at = text.find(said);
                    if (at != std::string_view::npos &&
                        (at == 0 || !std::isdigit(static_cast<unsigned char>(text[at - 1]))))
                        return said;
                }
    }
    return std::nullopt;
}

std::optional<std::string> telltale_in(std::string_view text, const Concealment& c) {
    for (const std::string& t : c.telltales)
        if (find_token(text, t) != std::string_view::npos) return t;
    return std::nullopt;
}

std::string conceal_text(std::string text, const Concealment& c) {
    if (c.roles) text = conceal_roles(std::move(text));
    if (c.shadow) text = conceal_shadow(std::move(text));
    for (const std::string& t : c.telltales)
        for (std::size_t at = find_token(text, t); at != std::string::npos;
             at = find_token(text, t, at + 1))
            text.replace(at, t.size(), "?");
    return text;
}

std::vector<DerivationLine> conceal(std::vector<DerivationLine> lines, const Concealment& c) {
    for (DerivationLine& l : lines) {
        if (!l.formula) {
            l.text = conceal_text(std::move(l.text), c);
            continue;
        }
        const bool by_name = has(c.hidden, l.name);
        if (!by_name && !telltale_in(printed(l), c)) continue;
        // The formula stays, with its numbers substituted (the givens) where they do not
        // state the answer; the value becomes "?".
        std::vector<std::string> kept;
        for (const std::string& step : l.steps)
            if (!telltale_in(step, c) &&
                (l.value.empty() || step.find(l.value) == std::string::npos))
                kept.push_back(step);
        l.steps = std::move(kept);
        l.value = "?";
        if (!l.text.empty() || l.steps.empty())
            l.text = l.name + (l.symbolic.empty() ? "" : " = " + l.symbolic) +
                     (l.steps.empty() ? "" : " = " + l.steps.front()) + " = ?";
    }
    return lines;
}

std::string count_text(std::uint64_t n, const Concealment* c) {
    return c && c->counts ? std::string("?") : std::to_string(n);
}

std::vector<std::string> concealed_derivation_text(const Rendered& r, RecordRef record,
                                                   Language lang, int precision,
                                                   const Concealment* c) {
    std::vector<std::string> lines = derivation_text(r, record, lang, precision);
    if (!c) return lines;
    // The structured lines, concealed, then printed as derivation_text prints them.
    DerivationOptions o;
    o.precision = precision;
    o.language = lang;
    std::vector<DerivationLine> structured;
    switch (record.kind) {
        case RecordKind::Pixels:
            structured = derive_pixel_lines(r.trace, record.index, o);
            break;
        case RecordKind::Scanlines:
            structured = derive_scanline_lines(r.trace, record.index, o);
            break;
        case RecordKind::Vertices:
            structured = derive_vertex_lines(r.trace, record.index, o);
            break;
        default:  // objects and triangles: their printed lines, the telltales hidden
            for (std::string& s : lines) s = conceal_text(std::move(s), *c);
            return lines;
    }
    return to_text(conceal(std::move(structured), *c));
}

std::vector<std::string> given_text(const QuestionInstance& q, Language lang) {
    const Concealment c = concealment_of(q);
    const std::vector<DerivationLine>& why = lang == Language::English ? q.why : q.why_ja;
    std::vector<DerivationLine> picked;
    for (const DerivationLine& l : why)
        if (l.formula && (has(c.given, l.name) || has(c.hidden, l.name))) {
            DerivationLine x = l;
            x.depth = 0;
            picked.push_back(std::move(x));
        }
    return to_text(conceal(std::move(picked), c));
}

}  // namespace shadelab::course
