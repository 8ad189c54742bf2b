// Reading a whole input file, with the checks every reader makes (read_file.h).
#include "shadelab/formats/read_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"

namespace shadelab::formats {

namespace {

std::string what_it_is(mode_t mode) {
    if (S_ISREG(mode)) return "";
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a device (character special file)";
    if (S_ISBLK(mode)) return "a device (block special file)";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

std::string with_article(const std::string& kind) {
    const bool vowel = !kind.empty() && std::strchr("AEIOUaeiou", kind[0]) != nullptr;
    return std::string(vowel ? "an " : "a ") + kind + " file";
}

// Closes a descriptor when the reading ends, however it ends.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::string not_regular_file(const std::filesystem::path& file) {
    struct stat st {};
    if (file.empty() || ::stat(file.c_str(), &st) != 0) return "";
    return what_it_is(st.st_mode);
}

std::string read_whole_file(const std::filesystem::path& file, const std::string& label,
                            const FileLimit& limit) {
    const std::string a_kind = with_article(limit.kind);
    auto refuse_kind = [&](mode_t mode) {
        throw InputError(ErrorCode::MissingFile, label,
                         "is " + what_it_is(mode) + ", expected " + a_kind);
    };
    // A NUL would cut the name the system sees ("a.json\0b" opens "a.json").
    if (file.native().find('\0') != std::string::npos)
        throw InputError(
            ErrorCode::MissingFile, label,
            "the " + limit.kind + " file's name holds a NUL byte, which no file name can");
    // What the path names, before it is opened: opening a device may already do something.
    struct stat st {};
    if (file.empty() || ::stat(file.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR || file.empty())
            throw InputError(ErrorCode::MissingFile, label,
                             "cannot open the " + limit.kind + " file, expected an existing file");
        throw InputError(ErrorCode::MissingFile, label,
                         "cannot open the " + limit.kind + " file: " + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) refuse_kind(st.st_mode);
    // Opened without blocking (a FIFO swapped in meanwhile opens at once), then checked again
    // on the descriptor itself: what is read is what was checked.
    const Descriptor in{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (in.fd < 0)
        throw InputError(ErrorCode::MissingFile, label,
                         "cannot read the " + limit.kind + " file: " + std::strerror(errno));
    if (::fstat(in.fd, &st) != 0 || !S_ISREG(st.st_mode)) refuse_kind(st.st_mode);
    auto too_large = [&](std::uintmax_t size) {
        throw InputError(ErrorCode::LimitExceeded, label,
                         limit.kind + " file of " + std::to_string(size) +
                             " bytes, expected at most " + std::to_string(limit.max_bytes) + " (" +
                             limit.limit_name + ")");
    };
    if (std::uintmax_t(st.st_size) > limit.max_bytes) too_large(std::uintmax_t(st.st_size));
    note_input(file, a_kind);
    std::string bytes(std::size_t(st.st_size), '\0');
    std::size_t used = 0;
    for (;;) {
        if (used == bytes.size()) {
            // The file may have grown since fstat: read on, in steps, up to one byte past the
            // limit (which is then refused).
            if (used > limit.max_bytes) too_large(used);
            bytes.resize(std::min<std::uintmax_t>(limit.max_bytes + 1, used + (64u << 10)));
        }
        const ssize_t n = ::read(in.fd, bytes.data() + used, bytes.size() - used);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw InputError(ErrorCode::MissingFile, label,
                             "cannot read the " + limit.kind + " file: " + std::strerror(errno));
        }
        if (n == 0) break;
        used += std::size_t(n);
    }
    if (used > limit.max_bytes) too_large(used);
    bytes.resize(used);
    return bytes;
}

}  // namespace shadelab::formats
