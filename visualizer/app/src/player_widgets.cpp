// The small drawing helpers the player's panels share (player_ui.h): tags over the image,
// wrapped lines, headings, textures.
#include <algorithm>

#include <SDL_opengl.h>

#include "player_ui.h"
#include "shadelab/app/text_wrap.h"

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
}

// One line of text wrapped to the panel (text_wrap.h: never inside a number), its
// continuation lines indented under its first.
void wrapped_line(const std::string& text, const ImVec4& colour) {
    const std::size_t lead = std::min(text.find_first_not_of(' '), text.size());
    const std::string indent = text.substr(0, lead), more = indent + "    ";
    const float width =
        std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(more.c_str()).x,
                 4.0f * ImGui::GetFontSize());
    const MeasureText measure = [](std::string_view t) {
        return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
    };
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    const std::vector<std::string> lines =
        wrap_text(std::string_view(text).substr(lead), width, measure);
    if (lines.empty()) ImGui::TextUnformatted("");
    for (std::size_t i = 0; i < lines.size(); ++i)
        ImGui::TextUnformatted(((i ? more : indent) + lines[i]).c_str());
    ImGui::PopStyleColor();
}

void heading(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, kHeading);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopStyleColor();
    ImGui::Separator();
}

void upload(unsigned& texture, int& tw, int& th, int w, int h, const std::uint8_t* rgb) {
    if (!texture) {
        GLuint t = 0;
        glGenTextures(1, &t);
        texture = t;
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // pixels stay pixels
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (tw != w || th != h) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        tw = w;
        th = h;
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    }
}

ImTextureID texture_id(unsigned t) {
    return reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(t));
}

}  // namespace shadelab::app::player_ui
