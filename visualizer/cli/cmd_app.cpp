// `shadelab app`: opens the visualizer; with --screenshot, renders a few frames, saves the
// window as PNG and exits (how the UI is tested and documented under Xvfb).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "shadelab/error.h"

#if SHADELAB_HAVE_APP
#include "shadelab/app/app.h"
#endif

namespace shadelab::cli {

namespace {

// How the hints name this tool so that they run as printed: what the ./shadelab launcher
// says (`shadelab` when it is on the PATH, else its full path), else this executable's path.
std::string command_name() {
    if (const char* c = std::getenv("SHADELAB_COMMAND"); c && *c) return c;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? "shadelab" : self.string();
}

// Printed when no window can be opened: how to run it anyway, and the tools that work
// without a display.
[[maybe_unused]] void print_no_display(const std::string& detail) {
    const std::string me = command_name();
    std::fprintf(stderr,
                 "shadelab app: no display found (%s).\n"
                 "  To run the visualizer without a screen, use a virtual X server:\n"
                 "    xvfb-run -a -s \"-screen 0 1600x1000x24\" %s app --screenshot "
                 "out/explorer.png\n"
                 "  The same work on the command line, no display needed:\n"
                 "    %s shade --theta 45 --alpha 20   every term of the local model, "
                 "with the numbers\n"
                 "    %s scene check lessons/scenes/four_spheres.json   validate a scene file\n",
                 detail.c_str(), me.c_str(), me.c_str(), me.c_str());
}

}  // namespace

void add_app_command(CLI::App& app) {
    struct Options {
        std::string screenshot;
        int frames = 3;
        std::string lang = "ja+en";
        int width = 1600;
        int height = 1000;
        float font_scale = 1.0f;
        float theta = -1.0f;
        bool figures = false;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("app", "Open the visualizer (the local-model explorer)");
    sub->add_option("--screenshot", opt->screenshot,
                    "Render --frames frames, save the window to this PNG file and exit "
                    "(its directory is made when missing)");
    sub->add_option("--frames", opt->frames, "Frames rendered before the screenshot")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    sub->add_option("--lang", opt->lang,
                    "Labels: ja (Japanese), en (English) or ja+en (Japanese with English)")
        ->capture_default_str()
        ->check(CLI::IsMember({"ja", "en", "ja+en"}));
    sub->add_option("--width", opt->width, "Window width in pixels")
        ->capture_default_str()
        ->check(CLI::Range(320, 8192));
    sub->add_option("--height", opt->height, "Window height in pixels")
        ->capture_default_str()
        ->check(CLI::Range(240, 8192));
    sub->add_option("--font-scale", opt->font_scale, "Text size, 0.6 to 2.5 (the + and − keys)")
        ->capture_default_str()
        ->check(CLI::Range(0.6f, 2.5f));
    sub->add_option("--theta", opt->theta, "The explorer's θ at start, degrees (0 to 180)")
        ->check(CLI::Range(0.0f, 180.0f));
    sub->add_flag("--show-figures", opt->figures,
                  "Start scrolled to the figures when the results scroll as one page (large "
                  "text, small window)");
    sub->callback([opt] {
#if SHADELAB_HAVE_APP
        app::RunOptions o;
        o.screenshot = opt->screenshot;
        o.frames = opt->frames;
        o.width = opt->width;
        o.height = opt->height;
        o.font_scale = opt->font_scale;
        o.theta_deg = opt->theta;
        o.scroll_to_figures = opt->figures;
        o.language = opt->lang == "ja"   ? app::Language::Japanese
                     : opt->lang == "en" ? app::Language::English
                                         : app::Language::JapaneseEnglish;
        const app::RunResult r = app::run_app(o);
        if (r.status == app::RunStatus::NoDisplay) {
            print_no_display(r.detail);
            throw CLI::RuntimeError(1);
        }
        if (r.status == app::RunStatus::Failed)
            throw InputError(ErrorCode::BadArgument, "--screenshot", r.detail);
        if (!opt->screenshot.empty()) std::printf("wrote %s\n", opt->screenshot.c_str());
#else
        std::fprintf(stderr,
                     "shadelab app: this build has no visualizer (SHADELAB_BUILD_APP=OFF).\n"
                     "  Use `shadelab shade` and `shadelab scene check` instead.\n");
        throw CLI::RuntimeError(1);
#endif
    });
}

}  // namespace shadelab::cli
