// The small drawing helpers the player's panels share (player_ui.h): tags over the image,
// wrapped lines, headings, textures (through the Gpu: gpu.h).
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "frame_wrap.h"
#include "player_ui.h"

namespace shadelab::app::player_ui {

// Text with a dark backing, so that it reads over any image; kept inside the clip rectangle.
void tag(ImDrawList* dl, ImVec2 at, ImU32 colour, const std::string& text) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 lo = dl->GetClipRectMin(), hi = dl->GetClipRectMax();
    at.x = std::max(lo.x + 2.0f, std::min(at.x, hi.x - size.x - 2.0f));
    at.y = std::max(lo.y + 1.0f, std::min(at.y, hi.y - size.y - 1.0f));
    dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1),
                      IM_COL32(0, 0, 0, 170), 3.0f);
    dl->AddText(at, colour, text.c_str());
    ImGui::LogText("%s\n", text.c_str());  // a log of the window (tests) holds the labels too
}

// One line of text wrapped to the panel (text_wrap.h: never inside a number), its
// continuation lines indented under its first.
void wrapped_line(const std::string& text, const ImVec4& colour) {
    const std::size_t lead = std::min(text.find_first_not_of(' '), text.size());
    const std::string indent = text.substr(0, lead), more = indent + "    ";
    // Measured unrounded, so that the pieces' widths add up to the line's; a pixel is kept
    // for the rounding up of the line's item (CalcTextSize's + 0.99999f comes out as + 1 in
    // float once the width is over 128), which would otherwise reach past the panel's edge.
    const float width = std::floor(
        std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(more.c_str()).x - 1.0f,
                 4.0f * ImGui::GetFontSize()));
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    const std::vector<std::string>& lines =
        frame_wrapped(std::string_view(text).substr(lead), width, Measure::Unrounded);
    if (lines.empty()) ImGui::TextUnformatted("");
    for (std::size_t i = 0; i < lines.size(); ++i)
        ImGui::TextUnformatted(((i ? more : indent) + lines[i]).c_str());
    ImGui::PopStyleColor();
}

void flow(float next_w) {
    const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
    const float limit = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (right + next_w <= limit) ImGui::SameLine();
}

float row_width() {
    return ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x;
}

std::string fit_caption(const std::string& text, float max_w) {
    const float pad = 2.0f * ImGui::GetStyle().FramePadding.x;
    if (ImGui::CalcTextSize(text.c_str()).x + pad <= max_w) return text;
    std::string out;
    // One pixel spare: ImGui rounds a text's width up to a whole pixel when it sizes the item,
    // which the pieces' widths summed by wrap_text do not.
    for (const std::string& l :
         frame_wrapped(text, std::max(max_w - pad - 1.0f, 1.0f), Measure::Rounded))
        out += (out.empty() ? "" : "\n") + l;
    return out;
}

void heading(const std::string& text) {
    wrapped_line(text, kHeading);  // a narrow panel's title on two lines rather than cut
    ImGui::Separator();
}

void upload(Gpu& gpu, TextureId& texture, int& tw, int& th, int w, int h, const std::uint8_t* rgb) {
    if (!texture)
        texture = gpu.create_texture(w, h, rgb);
    else if (tw != w || th != h)
        gpu.resize_texture(texture, w, h, rgb);
    else
        gpu.update_texture(texture, 0, w, h, rgb);
    tw = w;
    th = h;
}

ImTextureID texture_id(TextureId t) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t));
}

}  // namespace shadelab::app::player_ui
