// Reading a whole input file, with the checks every loader makes.
#include "read_file.h"

#include <fstream>
#include <sstream>

#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"

namespace shadelab::formats {

std::string read_whole_file(const std::filesystem::path& file, const std::string& label,
                            const std::string& kind, std::uintmax_t max_bytes,
                            const std::string& limit_name) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(ErrorCode::MissingFile, label,
                         "cannot open the " + kind + " file, expected an existing file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size > max_bytes)
        throw InputError(ErrorCode::LimitExceeded, label,
                         kind + " file of " + std::to_string(size) + " bytes, expected at most " +
                             std::to_string(max_bytes) + " (" + limit_name + ")");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(ErrorCode::MissingFile, label, "cannot read the " + kind + " file");
    note_input(file, std::string(kind == "OBJ" ? "an " : "a ") + kind + " file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace shadelab::formats
