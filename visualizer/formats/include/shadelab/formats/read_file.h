// Reading a whole input file the one way every reader does: regular files only (a device, a
// FIFO, a socket or a directory is refused with a message saying which it is, before anything
// is read from it, so /dev/zero never grows a buffer and a FIFO never blocks), at most a
// bounded number of bytes (counted while reading, so a file that grows meanwhile is refused
// too), and noted as an input of the run (input_files.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace shadelab::formats {

// What is read and how much of it may be: `kind` names the file in messages ("scene",
// "progress"), `max_bytes` bounds it and `limit_name` names the constant to raise
// ("kMaxSceneFileBytes in shadelab/formats/scene_file.h").
struct FileLimit {
    std::string kind;
    std::uintmax_t max_bytes;
    std::string limit_name;
};

// The file's bytes. Throws InputError naming `label`: MissingFile when it does not exist
// ("cannot open the scene file, expected an existing file"), is not a regular file ("is a
// directory, expected a scene file", "is a device (character special file), …", "is a FIFO
// (named pipe), …") or cannot be read (the system's reason); LimitExceeded when it holds more
// than `limit.max_bytes`. The file is noted as read in this run, described as "a KIND file".
std::string read_whole_file(const std::filesystem::path& file, const std::string& label,
                            const FileLimit& limit);

// "" when `file` is a regular file or does not exist, else what it is: "a directory", "a
// device (character special file)", "a device (block special file)", "a FIFO (named pipe)",
// "a socket". For a reader that opens a file itself (the progress file, which is locked).
std::string not_regular_file(const std::filesystem::path& file);

}  // namespace shadelab::formats
