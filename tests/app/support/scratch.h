// A directory of the test process's own for the files a test writes: made under the system's
// temporary directory with a unique name on first use, removed with everything in it when
// the process ends. ctest runs the test cases as processes side by side, and several
// checkouts run their suites on one machine: fixed names in /tmp would collide and stay.
#pragma once

#include <filesystem>
#include <string>

namespace shadelab::app::testing {

const std::filesystem::path& scratch_dir();

// A fresh folder `name` in scratch_dir() (emptied if it was there), removed at the end of
// its scope.
struct ScratchDir {
    std::filesystem::path path;
    explicit ScratchDir(const std::string& name);
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
};

}  // namespace shadelab::app::testing
