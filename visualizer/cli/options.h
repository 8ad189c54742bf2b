// Option parsing and progress output shared by the render, trace and bench subcommands.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "shadelab/raster.h"
#include "shadelab/scene.h"
#include "shadelab/trace.h"

namespace shadelab::cli {

// "flat" | "gouraud" | "phong"; throws InputError(BadArgument) naming `option`.
ShadingMode parse_shading(const std::string& text, const std::string& option);
// "640x480"; each side 1..8192 (the scene format's limit).
void parse_size(const std::string& text, const std::string& option, int& width, int& height);
// "X,Y" (two integers).
void parse_xy(const std::string& text, const std::string& option, int& x, int& y);
// The render options the render and bench commands share: --shading, --size, --no-shadows
// (an empty text keeps the scene's own value).
RenderOptions make_render_options(const std::string& shading, const std::string& size,
                                  bool no_shadows);
// "x0,y0,x1,y1": a pixel region [x0, x1) × [y0, y1).
void parse_region(const std::string& text, const std::string& option, TraceOptions& trace);
// "objects" | "triangles" | "scanlines" | "pixels".
TraceLevel parse_level(const std::string& text, const std::string& option);

// A one-line progress bar on stderr ("render  [#######.....]  62%"), drawn only when stderr
// is a terminal and the work takes longer than half a second.
class Progress {
public:
    explicit Progress(std::string label);
    ~Progress();
    void update(float fraction);

private:
    std::string label_;
    std::chrono::steady_clock::time_point start_;
    bool tty_ = false, drawn_ = false;
    int last_percent_ = -1;
};

// "12.3 MB", "512 B".
std::string format_bytes(std::uint64_t bytes);

}  // namespace shadelab::cli
