// Text wrapped for the window's panels through one cache kept across frames (wrap_cache.h):
// a panel whose text and width do not change wraps nothing from one frame to the next.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadelab::app {

// How a piece of text is measured: ImGui::CalcTextSize (rounded up to a whole pixel), or the
// font's CalcTextSizeA as it is (so that the pieces' widths add up to the line's).
enum class Measure { Rounded, Unrounded };

// wrap_text (text_wrap.h) of `text` to `width`, in the current font at its current size,
// for the current frame; valid until the next frame.
const std::vector<std::string>& frame_wrapped(std::string_view text, float width, Measure how);

}  // namespace shadelab::app
