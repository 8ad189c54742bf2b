// Output files through a temporary file and a rename (visualizer/formats/output_file.h): a
// name as long as the system allows (255 bytes) is written, its temporary name cut to fit.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "shadelab/formats/output_file.h"

namespace fs = std::filesystem;

TEST_CASE("An output name of 241 to 255 bytes is written (its temporary name fits)",
          "[formats][output]") {
    const fs::path dir = fs::path(SHADELAB_BINARY_DIR) / "test-output/output-file";
    fs::create_directories(dir);
    for (const std::size_t length : {240u, 241u, 250u, 255u}) {
        INFO("a name of " << length << " bytes");
        const fs::path file = dir / (std::string(length - 4, 'n') + ".txt");
        fs::remove(file);
        shadelab::formats::write_output_file(file, "written " + std::to_string(length));
        std::ifstream in(file, std::ios::binary);
        CHECK(std::string(std::istreambuf_iterator<char>(in), {}) ==
              "written " + std::to_string(length));
        // Written twice: the second time through a temporary beside the existing file.
        shadelab::formats::write_output_file(file, "again");
        std::ifstream again(file, std::ios::binary);
        CHECK(std::string(std::istreambuf_iterator<char>(again), {}) == "again");
        fs::remove(file);
    }
    // Nothing is left behind: no hidden temporary file.
    for (const auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string()[0] != '.');
}
