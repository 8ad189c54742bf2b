// PNG output through stb_image_write (Debian's libstb-dev).
#include "shadelab/formats/image_file.h"

#include <string>
#include <string_view>

#include <stb_image_write.h>

#include "shadelab/error.h"
#include "shadelab/formats/output_file.h"

namespace shadelab::formats {

void write_png(const std::filesystem::path& file, const Image& image) {
    const std::vector<std::uint8_t> rgb = to_rgb8(image);
    // Encoded in memory first, so that the file is replaced whole or not at all.
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   std::size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, rgb.data(),
                                image.width * 3))
        throw InputError(ErrorCode::MissingFile, file.string(), "cannot be encoded as PNG");
    write_output_file(file, png);
}

}  // namespace shadelab::formats
