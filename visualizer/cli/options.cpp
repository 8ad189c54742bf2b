// Option parsing and progress output shared by the subcommands.
#include "options.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"

namespace shadelab::cli {

ShadingMode parse_shading(const std::string& text, const std::string& option) {
    if (text == "flat") return ShadingMode::Flat;
    if (text == "gouraud") return ShadingMode::Gouraud;
    if (text == "phong") return ShadingMode::Phong;
    throw InputError(ErrorCode::BadArgument, option,
                     "expected flat, gouraud or phong, got '" + text + "'");
}

static bool read_ints(const std::string& text, char sep, int* out, int count) {
    std::istringstream in(text);
    for (int i = 0; i < count; ++i) {
        if (!(in >> out[i])) return false;
        if (i + 1 < count) {
            char c = 0;
            if (!(in >> c) || c != sep) return false;
        }
    }
    char rest = 0;
    return !(in >> rest);
}

void parse_size(const std::string& text, const std::string& option, int& width, int& height) {
    int v[2];
    if (!read_ints(text, 'x', v, 2) || v[0] < 1 || v[1] < 1 || v[0] > 8192 || v[1] > 8192)
        throw InputError(ErrorCode::BadArgument, option,
                         "expected WIDTHxHEIGHT with 1..8192 pixels per side, got '" + text + "'");
    width = v[0];
    height = v[1];
}

void parse_xy(const std::string& text, const std::string& option, int& x, int& y) {
    int v[2];
    if (!read_ints(text, ',', v, 2) || v[0] < 0 || v[1] < 0)
        throw InputError(ErrorCode::BadArgument, option,
                         "expected X,Y (two pixel indices >= 0), got '" + text + "'");
    x = v[0];
    y = v[1];
}

RenderOptions make_render_options(const std::string& shading, const std::string& size,
                                  bool no_shadows) {
    RenderOptions options;
    if (!shading.empty()) options.shading = parse_shading(shading, "--shading");
    if (!size.empty()) parse_size(size, "--size", options.width, options.height);
    options.shadows = !no_shadows;
    return options;
}

void parse_region(const std::string& text, const std::string& option, TraceOptions& trace) {
    int v[4];
    if (!read_ints(text, ',', v, 4) || v[0] < 0 || v[1] < 0 || v[2] <= v[0] || v[3] <= v[1])
        throw InputError(ErrorCode::BadArgument, option,
                         "expected x0,y0,x1,y1 with x0 < x1 and y0 < y1, got '" + text + "'");
    trace.region_x0 = v[0];
    trace.region_y0 = v[1];
    trace.region_x1 = v[2];
    trace.region_y1 = v[3];
}

TraceLevel parse_level(const std::string& text, const std::string& option) {
    if (text == "objects") return TraceLevel::Objects;
    if (text == "triangles") return TraceLevel::Triangles;
    if (text == "scanlines") return TraceLevel::Scanlines;
    if (text == "pixels") return TraceLevel::Pixels;
    throw InputError(ErrorCode::BadArgument, option,
                     "expected objects, triangles, scanlines or pixels, got '" + text + "'");
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
        const bool same = std::filesystem::equivalent(a, b, ec);
        if (!ec) return same;
    }
    const auto ca = std::filesystem::weakly_canonical(a, ec);
    if (ec) return false;
    const auto cb = std::filesystem::weakly_canonical(b, ec);
    return !ec && ca == cb;
}

void refuse_same_file(const std::string& output, const std::string& output_option,
                      const std::string& input, const std::string& input_what) {
    // A device (--out /dev/null with --trace /dev/null) is not replaced by writing it.
    std::error_code ec;
    const auto status = std::filesystem::status(output, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
        !std::filesystem::is_directory(status))
        return;
    if (!output.empty() && !input.empty() && same_file(output, input))
        throw InputError(ErrorCode::BadArgument, output_option,
                         "'" + output + "' is " + input_what + " ('" + input +
                             "'), expected another file name: the output would replace it");
}

void note_student_sources(const std::string& dir) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        const std::string ext = e.path().extension().string();
        if (e.path().filename() == "CMakeLists.txt")
            formats::note_input(e.path(), "the exercises' CMakeLists.txt");
        else if (ext == ".cpp" || ext == ".cc" || ext == ".cxx" || ext == ".h" || ext == ".hpp")
            formats::note_input(e.path(), "a source file of your exercises");
    }
}

CLI::Validator index_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::string expected =
                "expected an index in [0, " + std::to_string(kNone - 1) + "], got '" + text + "'";
            std::size_t used = 0;
            long long v = 0;
            try {
                v = std::stoll(text, &used, 10);
            } catch (const std::exception&) {
                return expected;
            }
            if (used != text.size() || v < 0 || v >= static_cast<long long>(kNone)) return expected;
            return {};
        },
        "INDEX");
}

CLI::Validator finite_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            std::size_t used = 0;
            double v = 0;
            try {
                v = std::stod(text, &used);
            } catch (const std::exception&) {
                return "expected a finite number, got '" + text + "'";
            }
            if (used != text.size() || !std::isfinite(v))
                return "expected a finite number, got '" + text + "'";
            return {};
        },
        "FINITE");
}

Progress::Progress(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), tty_(isatty(2) != 0) {}

Progress::~Progress() {
    if (drawn_) std::fprintf(stderr, "\n");
}

void Progress::update(float fraction) {
    if (!tty_) return;
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    if (!drawn_ && elapsed < std::chrono::milliseconds(500)) return;
    const int percent = int(fraction * 100.0f + 0.5f);
    if (percent == last_percent_) return;
    last_percent_ = percent;
    drawn_ = true;
    const int filled = percent / 5;
    std::fprintf(stderr, "\r%s  [%s%s] %3d%%", label_.c_str(),
                 std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(20 - filled), '.').c_str(), percent);
    std::fflush(stderr);
}

std::string format_bytes(std::uint64_t bytes) {
    char buf[32];
    if (bytes < 10'000)
        std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
    else if (bytes < 10'000'000)
        std::snprintf(buf, sizeof buf, "%.1f kB", double(bytes) / 1e3);
    else if (bytes < 10'000'000'000ull)
        std::snprintf(buf, sizeof buf, "%.1f MB", double(bytes) / 1e6);
    else
        std::snprintf(buf, sizeof buf, "%.2f GB", double(bytes) / 1e9);
    return buf;
}

}  // namespace shadelab::cli
