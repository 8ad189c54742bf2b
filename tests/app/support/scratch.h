// A directory of the test process's own for the files a test writes: made under the system's
// temporary directory with a unique name on first use, removed with everything in it when
// the process ends. ctest runs the test cases as processes side by side, and several
// checkouts run their suites on one machine: fixed names in /tmp would collide and stay.
#pragma once

#include <filesystem>

namespace shadelab::app::testing {

const std::filesystem::path& scratch_dir();

}  // namespace shadelab::app::testing
