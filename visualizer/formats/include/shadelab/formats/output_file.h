// Writing an output file without ever leaving a half-written or truncated one behind.
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

namespace shadelab::formats {

// Writes `bytes` as the whole of `file`. A regular file (or a new one) is written through a
// temporary file in the same directory, then renamed over it: a failed write (a full disk,
// no permission) leaves what was there untouched and throws. Other existing targets (a
// device such as /dev/null, a FIFO) are written directly, since they cannot be renamed over;
// a symbolic link is followed and the file it names replaced. A directory is refused.
// Throws InputError(MissingFile) naming the file and the system's reason.
void write_output_file(const std::filesystem::path& file, std::string_view bytes);
// The same for pieces written one after the other (a large file written from where its
// parts are, without first copying them into one buffer).
void write_output_file(const std::filesystem::path& file, std::span<const std::string_view> bytes);

}  // namespace shadelab::formats
