// Output files through a temporary file and a rename (see output_file.h); the temporaries
// are removed on SIGINT, SIGTERM and SIGHUP, and left by SIGKILL for the next writer
// (live_temporaries.h).
#include "shadelab/formats/output_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <span>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "live_temporaries.h"
#include "shadelab/error.h"

namespace shadelab::formats {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
    throw InputError(ErrorCode::MissingFile, file.string(), "cannot be written: " + why);
}

std::string reason(int error) {
    return std::strerror(error);
}

// Writes all of `bytes` to `fd`; returns 0 or the errno of the failure.
int write_one(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        bytes.remove_prefix(std::size_t(n));
    }
    return 0;
}

int write_all(int fd, std::span<const std::string_view> pieces) {
    for (std::string_view piece : pieces)
        if (const int error = write_one(fd, piece)) return error;
    return 0;
}

}  // namespace

void write_output_file(const std::filesystem::path& file, std::string_view bytes) {
    write_output_file(file, std::span<const std::string_view>(&bytes, 1));
}

void write_output_file(const std::filesystem::path& file, std::span<const std::string_view> bytes) {
    std::filesystem::path target = file;
    struct stat st {};
    const bool exists = ::stat(file.c_str(), &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) fail(file, "it is a directory, expected a file name");
    if (exists && !S_ISREG(st.st_mode)) {
        // A device or a FIFO: write it in place, and report a failure (/dev/full).
        const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) fail(file, reason(errno));
        const int error = write_all(fd, bytes);
        if (::close(fd) != 0 && error == 0) fail(file, reason(errno));
        if (error != 0) fail(file, reason(error));
        return;
    }
    // A symbolic link to a file: replace the file, keep the link.
    std::error_code ec;
    if (exists && std::filesystem::is_symlink(file, ec)) {
        const std::filesystem::path resolved = std::filesystem::canonical(file, ec);
        if (!ec) target = resolved;
    }

    static std::atomic<unsigned> counter{0};
    std::filesystem::path dir = target.parent_path();
    // The temporary name fits where the output's does: a name of up to 255 bytes (NAME_MAX) is
    // cut so that the dot and the ".tmp-PID-N" it adds still fit (it used to fail for names of
    // 241 to 255 bytes).
    const std::string suffix =
        ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    const std::string name = target.filename().string();
    constexpr std::size_t kNameMax = 255;
    const std::string temp_name =
        "." + name.substr(0, std::min(name.size(), kNameMax - 1 - suffix.size())) + suffix;
    const std::filesystem::path temp =
        dir.empty() ? std::filesystem::path(temp_name) : dir / temp_name;
    // What a writer of this output ended by SIGKILL (or a crash) left is removed now; this
    // one's temporary is removed by a SIGINT, SIGTERM or SIGHUP that ends the process.
    detail::remove_stale_temporaries(dir, name);
    const detail::LiveTemporary live(temp);
    const mode_t mode = exists ? (st.st_mode & 07777) : 0666;  // 0666 less the umask
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd < 0) fail(file, reason(errno));
    if (exists) (void)::fchmod(fd, mode);  // keep the replaced file's permissions
    int error = write_all(fd, bytes);
    if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL) error = errno;
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error == 0 && ::rename(temp.c_str(), target.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(temp.c_str());
        fail(file, reason(error));
    }
}

}  // namespace shadelab::formats
