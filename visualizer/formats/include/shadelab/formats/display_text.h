// Text read from a file, made safe to show in a message or a table.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace shadelab::formats {

inline constexpr std::size_t kShownTextChars = 60;  // the longest echo of a name or value

// `text` with control characters escaped (\n, \t, \r, \u001b, \u007f) and cut to at most
// `max_chars` characters (UTF-8 code points, never inside one), ending in "…" when cut:
// a 1 MB key or a name holding a terminal escape is shown as a short, harmless line.
std::string display_text(std::string_view text, std::size_t max_chars = kShownTextChars);

}  // namespace shadelab::formats
