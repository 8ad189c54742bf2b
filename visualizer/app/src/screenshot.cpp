// PNG files for the screenshot mode and its test: stb_image_write / stb_image, whose
// implementations Debian's libstb-dev ships compiled (libstb.so).
#include "shadelab/app/screenshot.h"

#include <set>

#include <stb_image.h>
#include <stb_image_write.h>

namespace shadelab::app {

bool write_png_bottom_up(const std::string& path, int width, int height,
                         const std::vector<std::uint8_t>& rgba) {
    if (width <= 0 || height <= 0 ||
        rgba.size() < static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
        return false;
    // glReadPixels gives the bottom row first; PNG wants the top row first.
    stbi_flip_vertically_on_write(1);
    const bool ok = stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4) != 0;
    stbi_flip_vertically_on_write(0);
    return ok;
}

PngStats read_png_stats(const std::string& path) {
    PngStats s;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &s.width, &s.height, &channels, 4);
    if (!data) return s;
    std::set<std::uint32_t> colours;
    const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
    for (std::size_t i = 0; i < n && colours.size() < 4096; ++i) {
        const unsigned char* p = data + 4 * i;
        colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
    stbi_image_free(data);
    s.distinct_colours = static_cast<int>(colours.size());
    s.ok = true;
    return s;
}

}  // namespace shadelab::app
