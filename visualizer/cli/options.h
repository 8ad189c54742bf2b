// Option parsing and progress output shared by the render, trace and bench subcommands.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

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

// Whether two paths name the same file: std::filesystem::equivalent when both exist, else
// their weakly canonical forms compared (two outputs not written yet).
bool same_file(const std::string& a, const std::string& b);
// Throws InputError(BadArgument) naming `output_option` when `output` is the same file as
// `other` (which `other_what` describes: "also the --out image"): two outputs of one run.
// That no output replaces an input is formats::refuse_overwriting_input's (input_files.h).
void refuse_same_file(const std::string& output, const std::string& output_option,
                      const std::string& other, const std::string& other_what);
// Notes the student's files in an exercises' directory as read (the compiler reads them, not
// this program): its CMakeLists.txt and the C++ sources beside it (input_files.h).
void note_student_sources(const std::string& dir);
// Validators for CLI11 options. An index (--object, --triangle, --vertex): an integer in
// [0, 4294967294], since records hold 32-bit indices and 4294967295 is kNone; a negative
// or larger value is an error, never wrapped or ignored.
CLI::Validator index_validator();
// A finite number (CLI::Range lets NaN through: every comparison with it is false).
CLI::Validator finite_validator();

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
