// Framebuffer → PNG (stb_image_write), and a small PNG reader for the end-to-end test.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab::app {

// Writes RGBA rows given bottom-up (as glReadPixels returns them) as a top-down PNG.
// Returns false when the file cannot be written.
bool write_png_bottom_up(const std::string& path, int width, int height,
                         const std::vector<std::uint8_t>& rgba);

struct PngStats {
    bool ok = false;
    int width = 0;
    int height = 0;
    int distinct_colours = 0;  // counted up to 4096
};
PngStats read_png_stats(const std::string& path);

}  // namespace shadelab::app
