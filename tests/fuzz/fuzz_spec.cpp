// libFuzzer target: figure specs through parse_spec (what load_spec calls once the file is
// read). Relative paths resolve against the scratch name "/fuzz": a spec is only read here,
// nothing it names is opened or drawn.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "fuzz_common.h"
#include "shadelab/figures/figure.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const std::vector<shadelab::figures::Request> requests =
            shadelab::figures::parse_spec(text, shadelab::fuzz::kLabel, "/fuzz");
        if (requests.empty()) std::abort();  // a spec holds at least one figure
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
    }
    return 0;
}
