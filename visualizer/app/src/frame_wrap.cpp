// The panels' wrapped text, cached per text, width, font and frame (frame_wrap.h).
#include "frame_wrap.h"

#include <cfloat>

#include <imgui.h>

#include "shadelab/app/wrap_cache.h"

namespace shadelab::app {

const std::vector<std::string>& frame_wrapped(std::string_view text, float width, Measure how) {
    static WrapCache cache;  // the window's panels are drawn on one thread
    const MeasureText rounded = [](std::string_view t) {
        return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
    };
    const MeasureText unrounded = [](std::string_view t) {
        return ImGui::GetFont()
            ->CalcTextSizeA(ImGui::GetFontSize(), FLT_MAX, 0.0f, t.data(), t.data() + t.size())
            .x;
    };
    const MeasureKey key{ImGui::GetCurrentContext(), ImGui::GetFont(), ImGui::GetFontSize(),
                         int(how)};
    return cache.lines(text, width, key, how == Measure::Rounded ? rounded : unrounded,
                       std::uint64_t(ImGui::GetFrameCount()));
}

}  // namespace shadelab::app
