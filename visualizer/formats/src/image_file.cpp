// PNG output through stb_image_write (Debian's libstb-dev).
#include "shadelab/formats/image_file.h"

#include <stb_image_write.h>

#include "shadelab/error.h"

namespace shadelab::formats {

void write_png(const std::filesystem::path& file, const Image& image) {
    const std::vector<std::uint8_t> rgb = to_rgb8(image);
    if (!stbi_write_png(file.string().c_str(), image.width, image.height, 3, rgb.data(),
                        image.width * 3))
        throw InputError(ErrorCode::MissingFile, file.string(), "cannot be written");
}

}  // namespace shadelab::formats
