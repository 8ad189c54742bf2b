// `shadelab app`: opens the visualizer; with --screenshot, renders a few frames, saves the
// window as PNG and exits (how the UI is tested and documented under Xvfb).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "options.h"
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
        std::string file, seek, grain, inspect, view, shading, image_size;
        bool play = false;
        float zoom = 0.0f;
        int bench_frames = 0;
        std::string lesson;
        std::size_t lesson_step = 0;
        std::uint64_t attempt = 0;
        std::string answer;
    };
    auto opt = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand(
        "app",
        "Open the visualizer: the step-through player on FILE, and the local-model explorer");
    sub->add_option("file", opt->file,
                    "A scene (.json) or a trace (.sltrace) to open in the player; without it the "
                    "explorer is shown");
    sub->add_option("--lesson", opt->lesson,
                    "A lesson (lessons/lessons/*.json): its panel beside the player, step by step")
        ->check(CLI::ExistingFile);
    CLI::Option* lesson_step =
        sub->add_option("--lesson-step", opt->lesson_step,
                        "Go to this step of the lesson (1-based) as a student would: each earlier "
                        "question answered with its computed answer (no progress is kept)")
            ->needs("--lesson")
            ->excludes("file")
            ->check(CLI::Range(std::size_t(1), std::size_t(100000)));
    sub->add_option("--attempt", opt->attempt,
                    "With --lesson-step: pose the step's random question with new numbers, "
                    "attempt K (as `shadelab lesson answer --attempt K`)")
        ->needs(lesson_step);
    CLI::Option* answer =
        sub->add_option("--answer", opt->answer,
                        "With --lesson-step: type this answer into the step's question and press "
                        "Check (a number, a choice's id, a pixel x,y)")
            ->needs(lesson_step);
    sub->add_option("--seek", opt->seek,
                    "Start at this step: a number, end, \"pixel X,Y\", \"scanline Y\", "
                    "\"triangle T\", \"vertex V\", \"object O\" (each may end in \"of object N\")");
    sub->add_option("--grain", opt->grain, "Stepping grain")
        ->check(CLI::IsMember({"object", "normal", "vertex", "triangle", "scanline", "pixel"}));
    sub->add_option("--inspect", opt->inspect, "X,Y: show this pixel in the inspector");
    sub->add_option("--view", opt->view, "The player's side view")
        ->check(CLI::IsMember({"inspector", "parameters", "normals", "lighting", "compare"}));
    sub->add_option("--shading", opt->shading, "Trace the scene in this mode")
        ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
    sub->add_option("--size", opt->image_size, "WxH: trace the scene at this image size");
    sub->add_flag("--play", opt->play, "Start playing");
    sub->add_option("--zoom", opt->zoom, "Canvas pixels per image pixel (centred on the step)")
        ->check(CLI::Range(0.25f, 256.0f));
    sub->add_option("--bench-frames", opt->bench_frames,
                    "Measure: scrub the whole trace over this many frames, then change n a few "
                    "times; print frame times and memory, then exit")
        ->check(CLI::Range(2, 100000));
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
    sub->callback([opt, answer] {
#if SHADELAB_HAVE_APP
        app::RunOptions o;
        o.screenshot = opt->screenshot;
        o.frames = opt->frames;
        o.width = opt->width;
        o.height = opt->height;
        o.font_scale = opt->font_scale;
        o.theta_deg = opt->theta;
        o.scroll_to_figures = opt->figures;
        o.open = opt->file;
        o.lesson = opt->lesson;
        o.lesson_drive.step = opt->lesson_step;
        o.lesson_drive.attempt = opt->attempt;
        if (*answer) o.lesson_drive.answer = opt->answer;
        o.seek = opt->seek;
        o.grain = opt->grain;
        o.inspect = opt->inspect;
        o.view = opt->view;
        o.shading = opt->shading;
        o.play = opt->play;
        o.zoom = opt->zoom;
        o.bench_frames = opt->bench_frames;
        // The same readers as render's --size and trace show's --pixel: "0x0" or "3,x" is an
        // error here too, not silently the scene's size or no pixel.
        if (!opt->image_size.empty())
            parse_size(opt->image_size, "--size", o.image_width, o.image_height);
        if (!opt->inspect.empty()) {
            int x = 0, y = 0;
            parse_xy(opt->inspect, "--inspect", x, y);
        }
        o.language = opt->lang == "ja"   ? app::Language::Japanese
                     : opt->lang == "en" ? app::Language::English
                                         : app::Language::JapaneseEnglish;
        const app::RunResult r = app::run_app(o);
        if (r.status == app::RunStatus::NoDisplay) {
            print_no_display(r.detail);
            throw CLI::RuntimeError(1);
        }
        if (r.status == app::RunStatus::Failed)
            throw InputError(ErrorCode::BadArgument, r.option, r.detail);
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
