// Line breaking for the explorer's text, without a window: the text is cut only where a
// reader expects it. Between words (after a space), and between two Japanese characters,
// but never inside a number ("0.884", "−0.500"), never between an operator and the number
// after it ("· 0.800"), never before a closing bracket or a Japanese comma/full stop and
// never after an opening bracket. ImGui's own wrapping breaks after '.', which splits
// numbers ("0.\n884"), and finds no place to break in Japanese text without spaces.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::app {

// The width of a text, in the caller's units (ImGui::CalcTextSize(...).x in the panel).
using MeasureText = std::function<float(std::string_view)>;

// `text` cut into lines no wider than `width` where possible; a single unbreakable piece
// wider than `width` (a very long number) is cut between characters. Lines carry no leading
// or trailing spaces. An empty text gives no lines.
std::vector<std::string> wrap_text(std::string_view text, float width, const MeasureText& measure);

}  // namespace shadelab::app
