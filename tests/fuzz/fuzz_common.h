// What every fuzz target shares: an InputError is the expected answer to bad input, and it
// must name its input and say what is wrong. Anything else (a crash, another exception, a
// sanitizer report, a hang, a huge allocation) is a finding.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "shadelab/error.h"

namespace shadelab::fuzz {

inline const std::string kLabel = "fuzz-input";

// Checks the message of an expected error; aborts (a finding) when it is empty or, for a
// reader's error, does not name the input (an OBJ file's error names the OBJ file first,
// then "(named by fuzz-input: /objects/0/file)").
inline void check_error(const InputError& e, bool names_input = true) {
    const std::string what = e.what();
    if (e.message().empty() || (names_input && what.find(kLabel) == std::string::npos)) {
        std::fprintf(stderr, "InputError without a place or a message: \"%s\"\n", what.c_str());
        std::abort();
    }
}

}  // namespace shadelab::fuzz
