// The app's panels without a window: ImGui's headless frame (a context, a display size, the
// default font atlas built, NewFrame and Render with no backend), a Gpu that keeps what the
// panels upload, and what the last frame drew (its vertices' colours, its textures).
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <imgui.h>

#include "shadelab/app/app.h"
#include "shadelab/app/gpu.h"

namespace shadelab::app::testing {

// An ImGui context for the test's lifetime, `w` × `h`, without a window.
struct HeadlessImGui {
    explicit HeadlessImGui(float w = 1280.0f, float h = 800.0f);
    ~HeadlessImGui();
    HeadlessImGui(const HeadlessImGui&) = delete;
    HeadlessImGui& operator=(const HeadlessImGui&) = delete;
};

// The textures the panels made, with their pixels as they would be on the GPU (ids from 1).
struct RecordingGpu : Gpu {
    struct Texture {
        int w = 0, h = 0;
        std::vector<std::uint8_t> rgb;
        int uploads = 0;  // creations, resizes and updates
    };
    std::vector<Texture> textures;  // texture id − 1
    TextureId create_texture(int w, int h, const std::uint8_t* rgb) override;
    void resize_texture(TextureId t, int w, int h, const std::uint8_t* rgb) override;
    void update_texture(TextureId t, int y0, int w, int rows, const std::uint8_t* rgb) override;
    const Texture& operator[](TextureId t) const { return textures.at(t - 1); }
};

// One frame as run_app draws it: NewFrame, draw_frame(s), Render.
void headless_frame(AppState& s);
// Return pressed and released, a frame each (Return mapped to a free key index).
void press_return(AppState& s);
// The same frame with ImGui's log on: every text it drew, as lines (the widgets' text and the
// canvas's labels; what lies outside a panel's visible part is not drawn, so not logged).
std::string frame_text(AppState& s);

// What the last frame drew: the vertices in exactly this colour (ImGui's packed ABGR, as
// ImGui::ColorConvertFloat4ToU32 gives); the textures its draw commands use (0: the font).
int vertices_of_colour(ImU32 colour);
std::set<TextureId> textures_drawn();
// The distinct colours of the last frame: its vertices' and its textures' pixels (`gpu`'s),
// as a screenshot of it would count them, short of blending and anti-aliasing.
std::size_t distinct_colours(const RecordingGpu& gpu);

}  // namespace shadelab::app::testing
