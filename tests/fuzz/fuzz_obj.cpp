// libFuzzer target: OBJ text through parse_obj (load_obj without the file).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.h"
#include "shadelab/formats/obj_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::Mesh mesh = shadelab::parse_obj(text, shadelab::fuzz::kLabel);
        (void)mesh;
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
    }
    return 0;
}
