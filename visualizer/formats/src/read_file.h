// Reading a whole input file, with the checks every loader makes (internal to formats).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace shadelab::formats {

// The file's bytes. Throws InputError naming `label`: MissingFile when it does not exist or
// cannot be read, LimitExceeded when it is larger than `max_bytes` (the message names
// `limit_name`, the constant to raise). `kind` names the file in messages ("scene", "OBJ").
// The file is noted as read in this run (input_files.h).
std::string read_whole_file(const std::filesystem::path& file, const std::string& label,
                            const std::string& kind, std::uintmax_t max_bytes,
                            const std::string& limit_name);

}  // namespace shadelab::formats
