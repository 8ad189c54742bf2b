// libFuzzer target: scene JSON through parse_scene. Relative OBJ paths resolve against
// tests/formats/data, so that seeds naming quad.obj or tetra.obj reach the OBJ reader too.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "fuzz_common.h"
#include "shadelab/formats/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path base_dir = SHADELAB_FUZZ_OBJ_DIR;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::Scene scene = shadelab::parse_scene(text, shadelab::fuzz::kLabel, base_dir);
        (void)scene;
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
    }
    return 0;
}
