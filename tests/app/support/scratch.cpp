// The test process's own directory for its files (scratch.h).
#include "app/support/scratch.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

#include <unistd.h>

namespace shadelab::app::testing {

namespace {

struct Scratch {
    std::filesystem::path path;
    Scratch() {
        std::string name =
            (std::filesystem::temp_directory_path() / "shadelab-tests-app-XXXXXX").string();
        if (::mkdtemp(name.data()) == nullptr) {
            std::perror("scratch_dir: mkdtemp");
            std::abort();
        }
        path = name;
    }
    ~Scratch() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

const std::filesystem::path& scratch_dir() {
    static const Scratch scratch;
    return scratch.path;
}

ScratchDir::ScratchDir(const std::string& name) : path(scratch_dir() / name) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
}

ScratchDir::~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
}

}  // namespace shadelab::app::testing
