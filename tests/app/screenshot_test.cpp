// The screenshot path: bottom-up framebuffer rows become a top-down PNG; and end to end, the
// real application under Xvfb writes a non-trivial screenshot. Without xvfb-run the
// end-to-end case exits with SHADELAB_SKIP_CODE after printing why, and ctest counts it as
// skipped (tests/CMakeLists.txt); it never passes without having run.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

// stb_image reads the PNG back pixel by pixel; static, so it cannot clash with the copy in
// the app library.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include "app/support/scratch.h"
#include "shadelab/app/screenshot.h"

using namespace shadelab::app;

TEST_CASE("A PNG written bottom-up reads back top-down", "[app][screenshot]") {
    // 2×2 given bottom-up (as glReadPixels gives them): the first row in memory, red, is the
    // bottom of the picture; the second, blue, the top. In the file the top row comes first.
    const std::vector<std::uint8_t> rgba = {255, 0, 0,   255, 255, 0, 0,   255,
                                            0,   0, 255, 255, 0,   0, 255, 255};
    const std::string path = (testing::scratch_dir() / "shadelab_screenshot_test.png").string();
    REQUIRE(write_png_bottom_up(path, 2, 2, rgba));
    const PngStats s = read_png_stats(path);
    CHECK(s.ok);
    CHECK(s.width == 2);
    CHECK(s.height == 2);
    CHECK(s.distinct_colours == 2);
    int w = 0, h = 0, channels = 0;
    stbi_uc* png = stbi_load(path.c_str(), &w, &h, &channels, 4);
    REQUIRE(png != nullptr);
    REQUIRE((w == 2 && h == 2));
    const auto rgb = [&](int x, int y) {
        const stbi_uc* p = png + 4 * (y * w + x);
        return std::vector<int>{p[0], p[1], p[2]};
    };
    CHECK(rgb(0, 0) == std::vector<int>{0, 0, 255});  // top row: blue
    CHECK(rgb(1, 0) == std::vector<int>{0, 0, 255});
    CHECK(rgb(0, 1) == std::vector<int>{255, 0, 0});  // bottom row: red
    CHECK(rgb(1, 1) == std::vector<int>{255, 0, 0});
    stbi_image_free(png);
    std::filesystem::remove(path);
    CHECK_FALSE(write_png_bottom_up(path, 2, 2, {1, 2, 3}));  // too few pixels
}

TEST_CASE("shadelab app --screenshot renders the explorer under Xvfb", "[app][e2e]") {
    // The command line is a build dependency of this test (tests/CMakeLists.txt): missing, it
    // is a failure, not a reason to skip.
    const std::string exe = SHADELAB_CLI;
    REQUIRE(std::filesystem::exists(exe));
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
        std::printf(
            "SKIPPED: xvfb-run is not installed (Debian packages xvfb and xauth; "
            "scripts/setup.sh installs them)\n");
        std::fflush(stdout);
        std::exit(SHADELAB_SKIP_CODE);
    }
    const std::string png = (testing::scratch_dir() / "shadelab_e2e_explorer.png").string();
    std::filesystem::remove(png);
    const std::string cmd = "xvfb-run -a -s \"-screen 0 1280x800x24\" \"" + exe +
                            "\" app --width 1280 --height 800 --frames 3 --screenshot \"" + png +
                            "\" > /dev/null 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const PngStats s = read_png_stats(png);
    REQUIRE(s.ok);
    CHECK(s.width == 1280);
    CHECK(s.height == 800);
    // Text, sliders, the swatch and the plot give hundreds of colours; a blank or
    // clear-colour-only frame gives one or two.
    CHECK(s.distinct_colours > 200);
    std::filesystem::remove(png);
}
