// The explorer's line breaking: numbers stay whole, Japanese breaks between characters; the
// wrapped lines kept per text, width and font from one frame to the next.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "shadelab/app/text_wrap.h"
#include "shadelab/app/wrap_cache.h"

using namespace shadelab::app;

namespace {
// A terminal-like measure: one unit per character, two for a Japanese one (3-byte UTF-8
// from U+3000 on), zero for a UTF-8 continuation byte.
float columns(std::string_view s) {
    float w = 0.0f;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        if ((c & 0xC0) == 0x80) continue;
        w += (c == 0xE3 || (c >= 0xE4 && c <= 0xE9) || c == 0xEF) ? 2.0f : 1.0f;
    }
    return w;
}
std::vector<std::string> wrap(std::string_view text, float width) {
    return wrap_text(text, width, columns);
}
}  // namespace

TEST_CASE("Numbers are never cut, operators stay with the number after them", "[app][wrap]") {
    // ImGui's wrapping gives "= 0.800 · 1.000 · 0." / "884" here.
    const auto lines = wrap("= 0.800 · 1.000 · 0.884", 19.0f);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == "= 0.800 · 1.000");
    CHECK(lines[1] == "· 0.884");
    CHECK(wrap("= 0.800 · 1.000 · 0.884", 40.0f) ==
          std::vector<std::string>{"= 0.800 · 1.000 · 0.884"});
    CHECK(wrap("L = −0.500 < 0 → 0", 8.0f) == std::vector<std::string>{"L", "= −0.500", "< 0 → 0"});
}

TEST_CASE("Japanese breaks between characters, not before a closing mark", "[app][wrap]") {
    // 3 つの角度は独立した入力（式のとおり）: ImGui breaks only after "3 ".
    const auto lines = wrap("3 つの角度は独立した入力（式のとおり）", 16.0f);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "3 つの角度は独立");  // 1 + 1 + 7 × 2 = 16 columns
    CHECK(lines[1] == "した入力（式のと");
    CHECK(lines[2] == "おり）");
    // "）" cannot start a line: "り）" moves down together (のとおり would fit 8 columns).
    const auto l2 = wrap("のとおり）", 8.0f);
    CHECK(l2 == std::vector<std::string>{"のとお", "り）"});  // not "のとおり" + "）"
    for (const auto& l : wrap("面が光源と反対向き、鏡面反射なし。", 6.0f)) {
        CHECK(l.rfind("、", 0) != 0);
        CHECK(l.rfind("。", 0) != 0);
        CHECK(columns(l) <= 8.0f);  // a kinsoku mark may make a line one character longer
    }
}

TEST_CASE("A piece wider than the line is cut between characters; empty gives nothing",
          "[app][wrap]") {
    CHECK(wrap("0123456789", 4.0f) == std::vector<std::string>{"0123", "4567", "89"});
    CHECK(wrap("", 10.0f).empty());
    CHECK(wrap("   ", 10.0f).empty());
    CHECK(wrap("a b", 100.0f) == std::vector<std::string>{"a b"});
}

TEST_CASE("Wrapping is linear: a long unbreakable run and 900 000 combining marks", "[app][wrap]") {
    // The work is counted as the bytes handed to the measure: a few per byte of text. (It
    // was quadratic: every cut of a long piece measured every prefix of what was left, and
    // an atom of zero-width marks was measured again whole for each mark.)
    std::size_t measured = 0, calls = 0;
    bool marks_have_width = true;
    const MeasureText counting = [&](std::string_view s) {
        measured += s.size();
        ++calls;
        float w = columns(s);
        if (!marks_have_width)  // a font whose combining marks take no room
            for (char c : s) w -= c == '\xcc' ? 1.0f : 0.0f;
        return w;
    };
    const std::string run(100000, '7');
    const auto lines = wrap_text(run, 40.0f, counting);
    REQUIRE(lines.size() == 2500);
    CHECK(lines.front() == std::string(40, '7'));
    REQUIRE(measured <= 3 * run.size());
    // "e" and 900 000 combining acute accents (U+0301, two bytes each, no width): one atom
    // whose width never grows past the line.
    std::string marks = "e";
    for (int i = 0; i < 900000; ++i) marks += "\xcc\x81";
    measured = calls = 0;
    marks_have_width = false;
    const auto one = wrap_text("a " + marks + " b", 40.0f, counting);
    CHECK(one.size() == 1);
    CHECK(measured <= 3 * marks.size());
    CHECK(calls <= 8);
    // The same when it is wider than the line: a font whose marks take a column each.
    measured = calls = 0;
    marks_have_width = true;
    const auto cut = wrap_text(marks, 1000.0f, counting);
    CHECK(cut.size() == 901);  // 1 + 900 000 units, 1000 a line
    CHECK(measured <= 3 * marks.size());
}

TEST_CASE("Wrapped lines are kept per text, width and font: a frame that changes none wraps none",
          "[app][wrap]") {
    WrapCache cache;
    int measured = 0;
    const MeasureText counting = [&](std::string_view s) {
        ++measured;
        return columns(s);
    };
    const std::string narration = "= 0.800 · 1.000 · 0.884";
    const MeasureKey font{nullptr, nullptr, 13.0f, 0};
    const std::vector<std::string> expected = {"= 0.800 · 1.000", "· 0.884"};
    CHECK(cache.lines(narration, 19.0f, font, counting, 1) == expected);
    const int first = measured;
    CHECK(first > 0);
    CHECK(cache.wraps() == 1);
    // Frames 1 (again), 2, 3: the same text at the same width is not measured again.
    for (std::uint64_t frame : {1u, 2u, 3u})
        CHECK(cache.lines(narration, 19.0f, font, counting, frame) == expected);
    CHECK(measured == first);
    CHECK(cache.wraps() == 1);
    // Another width, another font size, another way of measuring: wrapped anew, each once.
    CHECK(cache.lines(narration, 40.0f, font, counting, 3) ==
          std::vector<std::string>{"= 0.800 · 1.000 · 0.884"});
    CHECK(cache.lines(narration, 19.0f, MeasureKey{nullptr, nullptr, 26.0f, 0}, counting, 3) ==
          expected);
    CHECK(cache.lines(narration, 19.0f, MeasureKey{nullptr, nullptr, 13.0f, 1}, counting, 3) ==
          expected);
    CHECK(cache.wraps() == 4);
    CHECK(cache.size() == 4);
    // Another text is another entry; the text, not where it is kept, is the key.
    const std::string copy = narration;
    CHECK(cache.lines(copy, 19.0f, font, counting, 4) == expected);
    CHECK(cache.wraps() == 4);
    // Frame 4 looked up one entry: at frame 5 the three others (last used at frame 3) are dropped.
    CHECK(cache.lines("x", 19.0f, font, counting, 5) == std::vector<std::string>{"x"});
    CHECK(cache.size() == 2);
    // A frame count that goes back (a new window context counting from 0) empties the cache.
    CHECK(cache.lines(narration, 19.0f, font, counting, 0) == expected);
    CHECK(cache.size() == 1);
    CHECK(cache.wraps() == 6);
}
