// The app's panels without a window (headless.h).
#include "headless.h"

#include <algorithm>
#include <cstdint>

namespace shadelab::app::testing {

HeadlessImGui::HeadlessImGui(float w, float h) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(w, h);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int aw = 0, ah = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &aw, &ah);  // builds the (default) font atlas
}

HeadlessImGui::~HeadlessImGui() {
    ImGui::DestroyContext();
}

TextureId RecordingGpu::create_texture(int w, int h, const std::uint8_t* rgb) {
    textures.emplace_back();
    const TextureId t = TextureId(textures.size());
    resize_texture(t, w, h, rgb);
    return t;
}

void RecordingGpu::resize_texture(TextureId t, int w, int h, const std::uint8_t* rgb) {
    Texture& x = textures.at(t - 1);
    x.w = w;
    x.h = h;
    x.rgb.assign(rgb, rgb + std::size_t(w) * std::size_t(h) * 3);
    ++x.uploads;
}

void RecordingGpu::update_texture(TextureId t, int y0, int w, int rows, const std::uint8_t* rgb) {
    Texture& x = textures.at(t - 1);
    if (w != x.w || y0 < 0 || y0 + rows > x.h) return;  // outside: GL would refuse it too
    std::copy(rgb, rgb + std::size_t(w) * std::size_t(rows) * 3,
              x.rgb.begin() + std::ptrdiff_t(std::size_t(y0) * std::size_t(w) * 3));
    ++x.uploads;
}

void headless_frame(AppState& s) {
    ImGui::NewFrame();
    draw_frame(s);
    ImGui::Render();
}

void press_return(AppState& s) {
    constexpr int kEnter = 300;  // any free index of io.KeysDown
    ImGuiIO& io = ImGui::GetIO();
    io.KeyMap[ImGuiKey_Enter] = kEnter;
    io.KeysDown[kEnter] = true;
    headless_frame(s);
    io.KeysDown[kEnter] = false;
    headless_frame(s);
}

std::string frame_text(AppState& s) {
    std::string text;
    s.text_log = &text;
    headless_frame(s);
    s.text_log = nullptr;
    return text;
}

int vertices_of_colour(ImU32 colour) {
    int n = 0;
    const ImDrawData* d = ImGui::GetDrawData();
    for (int i = 0; d && i < d->CmdListsCount; ++i)
        for (const ImDrawVert& v : d->CmdLists[i]->VtxBuffer) n += v.col == colour;
    return n;
}

std::set<TextureId> textures_drawn() {
    std::set<TextureId> out;
    const ImDrawData* d = ImGui::GetDrawData();
    const ImTextureID font = ImGui::GetIO().Fonts->TexID;
    for (int i = 0; d && i < d->CmdListsCount; ++i)
        for (const ImDrawCmd& c : d->CmdLists[i]->CmdBuffer)
            out.insert(
                c.TextureId == font ? 0 : TextureId(reinterpret_cast<std::intptr_t>(c.TextureId)));
    return out;
}

std::size_t distinct_colours(const RecordingGpu& gpu) {
    std::set<std::uint32_t> seen;
    const ImDrawData* d = ImGui::GetDrawData();
    for (int i = 0; d && i < d->CmdListsCount; ++i)
        for (const ImDrawVert& v : d->CmdLists[i]->VtxBuffer) seen.insert(v.col & 0x00FFFFFFu);
    for (TextureId t : textures_drawn()) {
        if (t == 0 || t > gpu.textures.size()) continue;
        const std::vector<std::uint8_t>& p = gpu[t].rgb;
        for (std::size_t k = 0; k + 2 < p.size(); k += 3)
            seen.insert(std::uint32_t(p[k]) | std::uint32_t(p[k + 1]) << 8 |
                        std::uint32_t(p[k + 2]) << 16);
    }
    return seen.size();
}

}  // namespace shadelab::app::testing
