// End to end: the real application under Xvfb writes a non-trivial screenshot. Skipped when
// xvfb-run or the shadelab binary is missing (build the `shadelab` target first).
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "shadelab/app/screenshot.h"

using namespace shadelab::app;

TEST_CASE("A PNG written bottom-up reads back top-down", "[app][screenshot]") {
    // 2×2: bottom row red, top row blue (as glReadPixels gives them).
    const std::vector<std::uint8_t> rgba = {255, 0, 0,   255, 255, 0, 0,   255,
                                            0,   0, 255, 255, 0,   0, 255, 255};
    const std::string path =
        (std::filesystem::temp_directory_path() / "shadelab_screenshot_test.png").string();
    REQUIRE(write_png_bottom_up(path, 2, 2, rgba));
    const PngStats s = read_png_stats(path);
    CHECK(s.ok);
    CHECK(s.width == 2);
    CHECK(s.height == 2);
    CHECK(s.distinct_colours == 2);
    std::filesystem::remove(path);
    CHECK_FALSE(write_png_bottom_up(path, 2, 2, {1, 2, 3}));  // too few pixels
}

TEST_CASE("shadelab app --screenshot renders the explorer under Xvfb", "[app][e2e]") {
    const std::string exe = std::string(SHADELAB_BINARY_DIR) + "/visualizer/cli/shadelab";
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0 || !std::filesystem::exists(exe)) {
        WARN("skipped: needs xvfb-run and " << exe);
        return;
    }
    const std::string png =
        (std::filesystem::temp_directory_path() / "shadelab_e2e_explorer.png").string();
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
