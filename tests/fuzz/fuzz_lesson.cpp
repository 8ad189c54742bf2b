// libFuzzer target: lesson JSON through parse_lesson, its format alone (no rendering checks,
// which would take a render per input). Relative scene paths resolve against the shipped
// lessons' directory, so that seeds naming ../scenes/… reach the scene reader too.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "fuzz_common.h"
#include "shadelab/course/lesson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path base_dir = SHADELAB_FUZZ_LESSON_DIR;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::course::Lesson lesson =
            shadelab::course::parse_lesson(text, shadelab::fuzz::kLabel, base_dir, false);
        (void)lesson;
    } catch (const shadelab::InputError& e) {
        shadelab::fuzz::check_error(e);
    }
    return 0;
}
