// A student's exercise file checked for what it may not use (source_check.h).
#include "shadelab/grading/source_check.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

namespace shadelab::exercises {

namespace {

// The library's formulas and what leads to them: a student's file may not name them (but
// its own functions of the same name, in namespace student, unqualified).
const char* const kFormulas[] = {
    "reference_steps",
    "complete_steps",
    "evaluate_local_model",
    "evaluate_surface_light",
    "local_model_from_angles",
    "finish_local_model",
    "light_terms",
    "lambert_cos",
    "lambert_term",
    "lambert_diffuse",
    "phong_specular",
    "specular_power",
    "specular_gate",
    "specular_coefficient",
    "reflect_given_cos",
    "reflect_about_normal",
    "whole_power",
    "ambient_term",
    "composite_transparent",
    "transmission_K_t",
    "cos_beta_of",
    "interpolate_edge",
    "interpolate_span",
    "edge_weights",
    "span_weights",
    "span_inverse",
    "phong_normal",
    "mean_normal",
    "face_normal",
    "schlick_weight",
    "schlick_mix",
    "schlick_K_r",
    "render",
    "StepFunctions",
    // ways around the check
    "dlopen",
    "dlsym",
    "dlvsym",
    "asm",
    "__asm__",
    "__asm",
    "incbin",
    "__has_include",
    "_Pragma",
    "system",
    "popen",
    "execv",
    "execve",
    "execvp",
    "fork",
    "ptrace",
};

// The exercises' contracts (types only: the exercises package's include path).
const char* const kContracts[] = {"shadelab/steps.h", "shadelab/geometry.h", "shadelab/lighting.h"};

// The headers a file may include: the standard library's (no slash, no ".h" but the C
// headers), GLM's, and the contracts'.
bool allowed_header(const std::string& h, bool angled) {
    if (h.find("..") != std::string::npos || h.empty() || h[0] == '/') return false;
    if (angled && h.rfind("glm/", 0) == 0) return true;
    if (angled && h.find('/') == std::string::npos && h.find('.') == std::string::npos)
        return true;  // <cmath>, <algorithm>, <numbers> …
    return std::find(std::begin(kContracts), std::end(kContracts), h) != std::end(kContracts);
}

// Whether the quote at `quote` opens a raw string literal: R, LR, uR, UR or u8R just before
// it, as a token of its own (not the end of a longer name such as FOOR).
bool raw_string_prefix(const std::string& s, std::size_t quote) {
    std::size_t start = quote;
    while (start > 0 &&
           (std::isalnum(static_cast<unsigned char>(s[start - 1])) || s[start - 1] == '_'))
        --start;
    const std::string prefix = s.substr(start, quote - start);
    return prefix == "R" || prefix == "LR" || prefix == "uR" || prefix == "UR" || prefix == "u8R";
}

// The text with comments and string and character literals blanked (newlines kept, so that
// line numbers stay).
std::string code_only(const std::string& s) {
    std::string out = s;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.compare(i, 2, "//") == 0) {
            while (i < s.size() && s[i] != '\n') out[i++] = ' ';
            --i;
        } else if (s.compare(i, 2, "/*") == 0) {
            const std::size_t end = s.find("*/", i + 2);
            const std::size_t stop = end == std::string::npos ? s.size() : end + 2;
            for (; i < stop; ++i)
                if (s[i] != '\n') out[i] = ' ';
            --i;
        } else if (s[i] == '"' && raw_string_prefix(s, i)) {
            // R"delim( … )delim": no escapes, and it may run over lines (their ends kept).
            // Unterminated or with a delimiter over 16 characters: the rest of the file.
            const std::size_t open = s.find('(', i + 1);
            std::size_t end = s.size();
            if (open != std::string::npos && open - i <= 17) {
                const std::string close = ")" + s.substr(i + 1, open - i - 1) + "\"";
                const std::size_t at = s.find(close, open + 1);
                if (at != std::string::npos) end = at + close.size();
            }
            for (; i < end; ++i)
                if (s[i] != '\n') out[i] = ' ';
            --i;
        } else if (s[i] == '"' || s[i] == '\'') {
            // An #include's "file" is kept: the include lines are read from the raw text.
            const char q = s[i];
            for (++i; i < s.size() && s[i] != q && s[i] != '\n'; ++i) {
                if (s[i] == '\\') out[i++] = ' ';
                if (i < s.size() && s[i] != '\n') out[i] = ' ';
            }
        }
    }
    return out;
}

}  // namespace

std::string refused_text(const std::string& text, const std::string& name, const ExerciseEntry& e,
                         Language lang) {
    const std::string code = code_only(text);
    std::vector<std::string> problems;
    auto at = [&](std::size_t line, const std::string& en, const std::string& ja) {
        problems.push_back(name + ":" + std::to_string(line) + ": " + pick(lang, en, ja));
    };
    // What makes the compiler's lines differ from this check's, which are split at \n: a
    // line continued by a backslash (spliced to the next by the compiler, so a directive or a
    // name split over two lines, `#\` then `include "/dev/stdin"`, would pass unseen), a
    // carriage return not followed by \n (a line end to the compiler), form feeds and
    // vertical tabs (white space before a `#` to the compiler).
    std::size_t n = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++n;
        } else if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
            at(n, "a carriage return not followed by a newline is not allowed in an exercise",
               "改行 (LF) の付かない復帰文字 (CR) は演習では使えません");
        } else if (c == '\f' || c == '\v') {
            at(n, "a form feed or vertical tab is not allowed in an exercise",
               "改ページ文字や垂直タブは演習では使えません");
        } else if (c == '\\') {
            std::size_t j = i + 1;
            while (j < text.size() &&
                   (text[j] == ' ' || text[j] == '\t' || text[j] == '\f' || text[j] == '\v'))
                ++j;
            if (j < text.size() && (text[j] == '\n' || text[j] == '\r'))
                at(n, "a line continued with a backslash is not allowed in an exercise",
                   "バックスラッシュで続ける行は演習では使えません");
        }
    }
    std::istringstream raw_lines(text), code_lines(code);
    std::string raw, line;
    for (n = 1; std::getline(code_lines, line) && std::getline(raw_lines, raw); ++n) {
        // Preprocessor lines (`#`, or its digraph `%:`): #include of an allowed header only;
        // no #embed, no #pragma, no #line.
        const std::size_t hash = line.find_first_not_of(" \t");
        const bool digraph = hash != std::string::npos && line.compare(hash, 2, "%:") == 0;
        if (hash != std::string::npos && (line[hash] == '#' || digraph)) {
            std::istringstream d(line.substr(hash + (digraph ? 2 : 1)));
            std::string directive;
            d >> directive;
            if (directive == "include" || directive == "include_next" || directive == "import") {
                const std::size_t open = raw.find_first_of("<\"", raw.find(directive));
                const char close = open != std::string::npos && raw[open] == '<' ? '>' : '"';
                const std::size_t end =
                    open == std::string::npos ? std::string::npos : raw.find(close, open + 1);
                const std::string header =
                    end == std::string::npos ? std::string() : raw.substr(open + 1, end - open - 1);
                if (directive != "include" || !allowed_header(header, close == '>'))
                    at(n,
                       "#include of " + (header.empty() ? std::string("a macro") : header) +
                           " is not allowed: an exercise includes only the standard library, "
                           "GLM and the contracts, shadelab/steps.h, geometry.h, lighting.h",
                       (header.empty() ? std::string("マクロ") : header) +
                           " の #include は使えません: 標準ライブラリ, GLM と契約 "
                           "shadelab/steps.h, geometry.h, lighting.h だけです");
            } else if (directive == "embed" || directive == "pragma") {
                at(n, "#" + directive + " is not allowed in an exercise",
                   "#" + directive + " は演習では使えません");
            } else if (directive.rfind("line", 0) == 0 ||
                       (!directive.empty() &&
                        std::isdigit(static_cast<unsigned char>(directive[0])))) {
                // `#line 1 "/etc/passwd"` (or the line marker `# 1 "/etc/passwd"`) has the
                // compiler's messages name that file and quote its lines in the feedback.
                at(n,
                   "#line (or a line marker # N \"file\") is not allowed in an exercise: it "
                   "would have the compiler's messages quote another file",
                   "#line (または行マーカー # N \"file\") は演習では使えません: "
                   "コンパイラのメッセージが別のファイルを引用してしまう");
            }
            continue;
        }
        // Identifiers: the library's formulas, the namespace opened or renamed.
        for (std::size_t i = 0; i < line.size();) {
            if (!(std::isalpha(static_cast<unsigned char>(line[i])) || line[i] == '_')) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < line.size() &&
                   (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '_'))
                ++j;
            const std::string word = line.substr(i, j - i);
            const std::string before = line.substr(0, i);
            const std::size_t last = before.find_last_not_of(" \t");
            const bool qualified =
                last != std::string::npos && last >= 1 && before.compare(last - 1, 2, "::") == 0;
            const bool own =
                std::find(e.functions.begin(), e.functions.end(), word) != e.functions.end();
            const bool formula =
                std::find_if(std::begin(kFormulas), std::end(kFormulas),
                             [&](const char* f) { return word == f; }) != std::end(kFormulas);
            if (formula && (!own || qualified))
                at(n,
                   word +
                       " is not yours to call: the exercise is to write the formula (the "
                       "library's own functions, and ways around the sandbox, are refused)",
                   word +
                       " は呼べません: 演習は式を自分で書くことです (ライブラリの関数や "
                       "サンドボックスを避ける手段は使えません)");
            if (word == "shadelab") {
                const std::string rest = line.substr(j);
                const std::size_t next = rest.find_first_not_of(" \t");
                const bool scoped = next != std::string::npos && rest.compare(next, 2, "::") == 0;
                if (!scoped)
                    at(n, "the namespace shadelab may not be opened or renamed in an exercise",
                       "演習では名前空間 shadelab を開いたり別名にしたりできません");
            }
            i = j;
        }
    }
    if (problems.empty()) return "";
    std::string m = pick(lang, name + " is refused before it is built:\n",
                         name + " はビルドの前に拒否されました:\n");
    for (std::size_t k = 0; k < problems.size() && k < 10; ++k) m += "  " + problems[k] + "\n";
    if (problems.size() > 10)
        m += "  " + pick(lang, "and ", "他に ") + std::to_string(problems.size() - 10) +
             pick(lang, " more", " 件") + "\n";
    return m;
}

std::string refused_source(const std::filesystem::path& source, const ExerciseEntry& e,
                           Language lang) {
    std::ifstream in(source, std::ios::binary);
    if (!in) return "";
    std::ostringstream text;
    text << in.rdbuf();
    std::string refused = refused_text(text.str(), source.string(), e, lang);
    // A file of a contract's name beside the student's file is what a quoted #include finds
    // first: it would take the contract's place, unchecked.
    for (const char* contract : kContracts) {
        const std::filesystem::path beside = source.parent_path() / contract;
        std::error_code ec;
        if (!std::filesystem::exists(beside, ec)) continue;
        if (refused.empty())
            refused = pick(lang, source.string() + " is refused before it is built:\n",
                           source.string() + " はビルドの前に拒否されました:\n");
        refused +=
            "  " +
            pick(lang,
                 beside.string() + " would be included in place of the exercise's contract " +
                     contract + ": remove it",
                 beside.string() + " が演習の契約 " + contract +
                     " の代わりに読み込まれてしまいます: 削除してください") +
            "\n";
    }
    return refused;
}

}  // namespace shadelab::exercises
