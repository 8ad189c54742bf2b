// Images to PNG files (8-bit RGB, the clamped linear values, no gamma).
#pragma once

#include <filesystem>

#include "shadelab/raster.h"

namespace shadelab::formats {

// Encodes in memory, then writes through a temporary file and a rename (output_file.h).
// Throws InputError(MissingFile) naming the file if it cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);

}  // namespace shadelab::formats
