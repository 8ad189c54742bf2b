// Grading an answer typed by the student (a number, a choice, a pixel) against the question
// as posed: the verdict, the expected answer, the typical slip the answer matches, the rule
// and the derivation, in the student's language.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "question_internal.h"
#include "shadelab/course/concealment.h"
#include "shadelab/error.h"

namespace shadelab::course {

std::string answer_text(const QuestionInstance& q) {
    switch (q.question.kind) {
        case QuestionKind::Number: {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.6g", q.expected);
            return buf;
        }
        case QuestionKind::Choice:
            return q.choices[q.correct_choice].id;
        case QuestionKind::Pixel:
            return std::to_string(q.x) + "," + std::to_string(q.y);
    }
    return "";
}

namespace {

// An answer as a Japanese input method types it, in ASCII: full-width digits and signs
// (０-９ ． ， － ＋, U+FF10-FF19, U+FF0E, U+FF0C, U+FF0D, U+FF0B), the minus sign U+2212 and the
// ideographic space U+3000; leading and trailing spaces dropped.
std::string ascii_answer(std::string_view answer) {
    std::string out;
    for (std::size_t i = 0; i < answer.size();) {
        const auto b = [&](std::size_t k) {
            return i + k < answer.size() ? static_cast<unsigned char>(answer[i + k]) : 0u;
        };
        if (b(0) == 0xEF && b(1) == 0xBC && b(2) >= 0x90 && b(2) <= 0x99) {
            out += char('0' + (b(2) - 0x90));
        } else if (b(0) == 0xEF && b(1) == 0xBC &&
                   (b(2) == 0x8E || b(2) == 0x8C || b(2) == 0x8D || b(2) == 0x8B)) {
            out += b(2) == 0x8E ? '.' : b(2) == 0x8C ? ',' : b(2) == 0x8D ? '-' : '+';
        } else if (b(0) == 0xE2 && b(1) == 0x88 && b(2) == 0x92) {
            out += '-';
        } else if (b(0) == 0xE3 && b(1) == 0x80 && b(2) == 0x80) {
            out += ' ';
        } else {
            out += answer[i];
            ++i;
            continue;
        }
        i += 3;
    }
    const std::size_t first = out.find_first_not_of(' ');
    if (first == std::string::npos) return "";
    return out.substr(first, out.find_last_not_of(' ') - first + 1);
}

}  // namespace

Text quantity_label(const QuestionInstance& q) {
    const Trace& t = q.rendered.trace;
    const std::string ch = std::string(" (") + q.question.channel + ")";
    switch (q.question.quantity) {
        case Quantity::cos_theta:
            return {"cos θ", "cos θ"};
        case Quantity::cos_alpha:
            return {"cos α", "cos α"};
        case Quantity::cos_n_alpha:
            return {"cos^n α", "cos^n α"};
        case Quantity::K_t:
        case Quantity::model_K_t:
            return {"K_t", "K_t"};
        case Quantity::x_a:
        case Quantity::x_b:
        case Quantity::m: {
            const std::string n(to_string(q.question.quantity));
            return {n, n};
        }
        case Quantity::I_vertex: {
            std::string v = "?";
            if (q.record && q.record->kind == RecordKind::Vertices &&
                q.record->index < t.vertices.size())
                v = "v" + std::to_string(t.vertices[q.record->index].vertex);
            return {"頂点 " + v + " の I" + ch, "I at vertex " + v + ch};
        }
        case Quantity::lighting_evaluations:
            return {"照明計算の回数", "the number of lighting evaluations"};
        case Quantity::model_L_d:
            return {"L_d" + ch, "L_d" + ch};
        case Quantity::model_L_r:
            return {"L_r" + ch, "L_r" + ch};
        case Quantity::model_L_c:
            return {"L_c" + ch, "L_c" + ch};
        case Quantity::model_L:
            return {"L" + ch, "L" + ch};
        default: {
            const std::string n(to_string(q.question.quantity));
            return {n + ch, n + ch};
        }
    }
}

Feedback grade(const QuestionInstance& q, std::string_view typed, Language lang) {
    const std::string ascii = ascii_answer(typed);
    const std::string_view answer = ascii;
    auto say = [lang](const std::string& en, const std::string& ja) {
        return pick(lang, Text{ja, en});
    };
    // What the answer should have been, in each language: {ja, en}.
    auto bad = [&](const Text& expected) -> Feedback {
        throw InputError(
            ErrorCode::BadArgument, "answer",
            say("expected " + expected.en + ", got \"" + std::string(typed) + "\"",
                expected.ja + "を入力してください（入力: \"" + std::string(typed) + "\"）"));
    };
    Feedback f;
    std::string given;
    const QuestionKind kind = q.question.kind;
    const Text name = quantity_label(q);
    if (kind == QuestionKind::Number) {
        const std::string text(answer);
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
            return bad({"数値", "a number"});
        f.correct = std::fabs(v - q.expected) <= double(q.question.tolerance) + 1e-9;
        given = text;
        const std::string expected =
            num(q.expected, 4) + " (± " + num(q.question.tolerance, 4) + ")";
        f.lines.push_back(
            f.correct
                ? say("correct: " + name.en + " = " + expected,
                      "正解: " + name.ja + " = " + expected)
                : say("not yet: you answered " + given + "; expected " + name.en + " = " + expected,
                      "不正解: 答え " + given + "; 正しくは " + name.ja + " = " + expected));
        if (!f.correct)
            for (const Slip& s : q.slips)
                if (std::fabs(v - s.value) <=
                    std::max(double(q.question.tolerance), 0.0015 * std::fabs(s.value))) {
                    f.slip = s;
                    break;
                }
    } else if (kind == QuestionKind::Choice) {
        const std::string text(answer);
        std::size_t chosen = q.choices.size();
        for (std::size_t i = 0; i < q.choices.size(); ++i)
            if (q.choices[i].id == text || std::to_string(i + 1) == text) chosen = i;
        if (chosen == q.choices.size()) {
            std::string ids;
            for (std::size_t i = 0; i < q.choices.size(); ++i)
                ids += (i ? ", " : "") + q.choices[i].id;
            return bad({ids + " のいずれか", "one of " + ids});
        }
        f.correct = chosen == q.correct_choice;
        const ChoiceOption& c = q.choices[q.correct_choice];
        const std::string right_en = c.id + " (" + c.label.en + ")";
        const std::string right_ja = c.id + "（" + c.label.ja + "）";
        f.lines.push_back(
            f.correct
                ? say("correct: " + right_en, "正解: " + right_ja)
                : say("not yet: you chose " + q.choices[chosen].id + "; expected " + right_en,
                      "不正解: 選んだのは " + q.choices[chosen].id + "; 正しくは " + right_ja));
        // A conceptual question says why the option picked is not it, then why the right one is.
        if (!f.correct && q.question.quantity == Quantity::conceptual)
            f.lines.push_back(say(q.choices[chosen].id + ": " + q.question.options[chosen].why.en,
                                  q.choices[chosen].id + ": " + q.question.options[chosen].why.ja));
    } else {
        int x = 0, y = 0;
        const std::string text(answer);
        const std::size_t comma = text.find(',');
        if (comma == std::string::npos) return bad({"画素の座標「x,y」", "a pixel x,y"});
        const auto r1 = std::from_chars(text.data(), text.data() + comma, x);
        const auto r2 = std::from_chars(text.data() + comma + 1, text.data() + text.size(), y);
        if (r1.ec != std::errc() || r1.ptr != text.data() + comma || r2.ec != std::errc() ||
            r2.ptr != text.data() + text.size())
            return bad({"画素の座標「x,y」", "a pixel x,y"});
        const int dist = std::max(std::abs(x - q.x), std::abs(y - q.y));
        f.correct = dist <= int(q.question.tolerance);
        const std::string at = "(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ")";
        const std::string tol = std::to_string(int(q.question.tolerance));
        f.lines.push_back(
            f.correct
                ? say("correct: " + at + " (within " + tol + " pixels)",
                      "正解: " + at + "（" + tol + " 画素以内）")
                : say("not yet: you clicked (" + std::to_string(x) + ", " + std::to_string(y) +
                          "), " + std::to_string(dist) + " pixels away; expected " + at,
                      "不正解: (" + std::to_string(x) + ", " + std::to_string(y) + ") は " +
                          std::to_string(dist) + " 画素離れている; 正しくは " + at));
        if (!f.correct)
            for (const Slip& s : q.slips) {
                if (std::max(std::abs(x - s.x), std::abs(y - s.y)) <= int(q.question.tolerance))
                    f.slip = s;
            }
    }
    if (f.slip)
        f.lines.push_back(
            say("your answer is what you get with " + f.slip->en + ": " + f.slip->formula + " = " +
                    (kind == QuestionKind::Pixel ? std::string() : num(f.slip->value, 4)),
                "その答えは「" + f.slip->ja + "」の結果: " + f.slip->formula +
                    (kind == QuestionKind::Pixel ? std::string() : " = " + num(f.slip->value, 4))));
    if (!q.reason.en.empty()) f.lines.push_back(say("why: " + q.reason.en, "理由: " + q.reason.ja));
    const std::vector<DerivationLine>& why = lang == Language::English ? q.why : q.why_ja;
    if (!why.empty()) {
        // The derivation opens at the asked quantity: its lines first, then the whole.
        const Concealment c = concealment_of(q);
        std::vector<DerivationLine> asked;
        for (const DerivationLine& l : why)
            if (l.formula &&
                std::find(c.hidden.begin(), c.hidden.end(), l.name) != c.hidden.end()) {
                DerivationLine x = l;
                x.depth = 0;
                asked.push_back(std::move(x));
            }
        if (!asked.empty() && kind == QuestionKind::Number) {
            f.lines.push_back(say(name.en + ", from the derivation:", name.ja + "（導出から）:"));
            for (const std::string& l : to_text(asked)) f.lines.push_back("  " + l);
        }
        f.lines.push_back(say("the derivation:", "導出:"));
        for (const std::string& l : to_text(why)) f.lines.push_back("  " + l);
    }
    if (!q.question.explanation.en.empty()) f.lines.push_back(pick(lang, q.question.explanation));
    return f;
}

}  // namespace shadelab::course
