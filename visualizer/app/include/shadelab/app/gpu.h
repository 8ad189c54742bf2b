// What the player's panels ask of the graphics card: RGB8 textures of the images they show,
// made, resized and updated row by row. The window passes its OpenGL implementation
// (gpu_opengl.cpp); without a window, tests pass one that records the pixels (or NullGpu,
// which keeps nothing), so the panels run in ImGui's headless frames. Nothing else in the
// panels touches the GPU.
#pragma once

#include <cstdint>

namespace shadelab::app {

using TextureId = unsigned;  // 0: no texture

struct Gpu {
    virtual ~Gpu() = default;
    // A new w × h RGB8 texture (nearest filtering: pixels stay pixels) holding `rgb`, w × h
    // pixels, rows top-down.
    virtual TextureId create_texture(int w, int h, const std::uint8_t* rgb) = 0;
    // Texture `t` made w × h again, holding `rgb`.
    virtual void resize_texture(TextureId t, int w, int h, const std::uint8_t* rgb) = 0;
    // Rows y0 .. y0 + rows − 1 of texture `t` (w pixels wide) replaced by `rgb`.
    virtual void update_texture(TextureId t, int y0, int w, int rows, const std::uint8_t* rgb) = 0;
};

// Hands out texture ids and keeps nothing: the default of PlayerUi (player_panel.h) until the
// window or a test gives it another.
struct NullGpu : Gpu {
    TextureId create_texture(int, int, const std::uint8_t*) override { return ++made; }
    void resize_texture(TextureId, int, int, const std::uint8_t*) override {}
    void update_texture(TextureId, int, int, int, const std::uint8_t*) override {}
    TextureId made = 0;
};
inline Gpu& null_gpu() {  // one NullGpu for all
    static NullGpu gpu;
    return gpu;
}

}  // namespace shadelab::app
