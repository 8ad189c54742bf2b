// The window's Gpu (gpu.h) in OpenGL, and the frame's other calls to it, private to the app:
// every GL call of the app is in gpu_opengl.cpp. Needs the window's GL context current.
#pragma once

#include <cstdint>
#include <vector>

#include "shadelab/app/gpu.h"

namespace shadelab::app::gl {

struct OpenGlGpu : Gpu {
    TextureId create_texture(int w, int h, const std::uint8_t* rgb) override;
    void resize_texture(TextureId t, int w, int h, const std::uint8_t* rgb) override;
    void update_texture(TextureId t, int y0, int w, int rows, const std::uint8_t* rgb) override;
};

// The frame's start: the viewport w × h, cleared to the window's background; `player`: to the
// colour the player's full-window panel would have blended over it (that panel then draws no
// background: 1.6 M fewer pixels a frame at 1600 × 1000 for software OpenGL to fill).
void clear_frame(int w, int h, bool player = false);
// The back buffer read, w × h RGBA8, bottom row first (as write_png_bottom_up takes it).
std::vector<std::uint8_t> read_frame(int w, int h);
void finish();  // waits until the GPU has drawn everything asked of it (glFinish)

}  // namespace shadelab::app::gl
