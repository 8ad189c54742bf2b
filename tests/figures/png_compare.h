// A figure's PNG against its stored reference, with the figures' one tolerance: the mean
// absolute difference over all channels at most 2 (of 255) and at most 1% of the pixels off
// by more than 64 in some channel. Anti-aliasing and glyph rasterising may move a level; a
// misplaced label or curve moves far more. SHADELAB_UPDATE_FIGURE_REFERENCES=1 makes the
// tests write the references instead (then look at them).
#pragma once

#include <cstdlib>
#include <filesystem>

#include <stb/stb_image.h>
#include <catch2/catch.hpp>

namespace shadelab::test {

inline bool updating_figure_references() {
    return std::getenv("SHADELAB_UPDATE_FIGURE_REFERENCES") != nullptr;
}

inline void check_png_matches(const std::filesystem::path& made,
                              const std::filesystem::path& reference) {
    INFO(made.string() << " against " << reference.string());
    int w0, h0, n0, w1, h1, n1;
    unsigned char* a = stbi_load(made.string().c_str(), &w0, &h0, &n0, 3);
    unsigned char* b = stbi_load(reference.string().c_str(), &w1, &h1, &n1, 3);
    REQUIRE(a);
    REQUIRE(b);
    REQUIRE(w0 == w1);
    REQUIRE(h0 == h1);
    double sum = 0;
    std::size_t far = 0;
    const std::size_t n = std::size_t(w0) * std::size_t(h0);
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(a[3 * i + c]) - int(b[3 * i + c]));
            sum += d;
            worst = std::max(worst, d);
        }
        if (worst > 64) ++far;
    }
    stbi_image_free(a);
    stbi_image_free(b);
    CHECK(sum / double(3 * n) <= 2.0);
    CHECK(double(far) <= 0.01 * double(n));
}

}  // namespace shadelab::test
