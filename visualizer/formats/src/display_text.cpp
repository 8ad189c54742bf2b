// Text from files made safe to echo (display_text.h).
#include "shadelab/formats/display_text.h"

#include <cstdio>

namespace shadelab::formats {

std::string display_text(std::string_view text, std::size_t max_chars) {
    std::string out;
    std::size_t chars = 0;
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        // One character: an escape for a control byte, else a whole UTF-8 sequence.
        std::string piece;
        std::size_t length = 1;
        if (c == '\n') {
            piece = "\\n";
        } else if (c == '\t') {
            piece = "\\t";
        } else if (c == '\r') {
            piece = "\\r";
        } else if (c < 0x20 || c == 0x7f) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", unsigned(c));
            piece = buffer;
        } else {
            if (c >= 0xf0)
                length = 4;
            else if (c >= 0xe0)
                length = 3;
            else if (c >= 0xc0)
                length = 2;
            if (i + length > text.size()) length = text.size() - i;
            piece.assign(text.substr(i, length));
        }
        if (chars == max_chars) return out + "…";
        out += piece;
        ++chars;
        i += length;
    }
    return out;
}

}  // namespace shadelab::formats
