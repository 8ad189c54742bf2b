// `shadelab app`: opens the visualizer; with --screenshot, renders a few frames, saves the
// window as PNG and exits (how the UI is tested and documented under Xvfb).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "lang.h"
#include "options.h"
#include "shadelab/error.h"
#include "shadelab/formats/input_files.h"
#include "shadelab/formats/trace_file.h"
#include "shadelab/grading/results.h"
#include "shadelab/grading/student_build.h"
#include "shadelab/grading/subprocess.h"
#include "shadelab/trace_compare.h"

#if SHADELAB_HAVE_APP
#include "shadelab/app/app.h"
#include "shadelab/course/lesson.h"
#include "shadelab/course/progress.h"
#include "shadelab/formats/scene_file.h"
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

// shadelab app --exercise: which exercise, whose module, how long its render may run.
struct ExerciseArgs {
    std::string name, dir = "my-exercises", module, variant;
    double time_limit = 10.0;
};

#if SHADELAB_HAVE_APP
namespace fs = std::filesystem;

// A directory of its own under the system's temporary one, removed with everything in it.
struct TempDir {
    fs::path path;
    TempDir() {
        std::string name = (fs::temp_directory_path() / "shadelab-app-XXXXXX").string();
        if (!mkdtemp(name.data()))
            throw InputError(ErrorCode::MissingFile, name, "cannot make a temporary directory");
        path = name;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

// What the window opens for --exercise: the reference's trace and the student's, named, and
// what went wrong on the way (shown in the window and on stderr; the rest still opens).
struct Sides {
    std::string reference, student, reference_label, student_label, message;
};

void add_message(Sides& s, const std::string& m) {
    s.message += (s.message.empty() ? "" : "\n") + m;
}

// The exercise's render case(s) traced by the grader: the student's module runs in the
// grader's forked check process (a crash, an exception or an endless loop stays there),
// which writes each trace to `temp`; we read the files.
Sides exercise_sides(const ExerciseArgs& a, Language lang, const fs::path& temp) {
    using namespace exercises;
    Sides sides;
    std::vector<ExerciseEntry> list;
    const ExerciseEntry* entry = nullptr;
    try {
        list = list_exercises();
        entry = &find_entry(list, a.name, lang);
    } catch (const InputError& e) {
        add_message(sides, e.what());
        return sides;
    }
    std::string module = a.module;
    if (module.empty()) {
        try {
            configure_exercises(a.dir, lang);
            const ModuleBuild built = build_exercise_module(a.dir, *entry, lang);
            if (!built.error.empty())
                add_message(sides, built.error);
            else
                module = built.module.string();
        } catch (const InputError& e) {
            add_message(sides, e.what());
        }
    } else if (!fs::is_regular_file(module)) {
        add_message(sides, module + ": " + pick(lang, "no such module file", "モジュールがない"));
        module.clear();
    }
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", a.time_limit);
    const auto grade = [&](bool reference, std::string& output) {
        std::vector<std::string> args = {
            grader_path(), "--exercise",  entry->name,
            "--traces",    temp.string(), "--time-limit",
            limit,         "--lang",      std::string(to_string(lang))};
        if (reference) {
            args.push_back("--reference");
        } else {
            args.insert(args.end(), {"--module", module});
            if (!a.variant.empty()) args.insert(args.end(), {"--variant", a.variant});
        }
        return run_program(args, output);
    };
    std::string output;
    bool student_ran = false;
    if (!module.empty()) {
        if (grade(false, output) != 0) {
            add_message(sides, pick(lang, "the grader could not load the module: ",
                                    "採点プログラムがモジュールを読み込めなかった: ") +
                                   last_lines(output, 10));
        } else {
            student_ran = true;
            try {  // a check that crashed, threw or ran too long: its words
                for (const exercises::CheckResult& c :
                     exercises::exercise_result_from_json(output).checks)
                    if (c.status != exercises::CheckStatus::Passed) add_message(sides, c.output);
            } catch (const std::exception& e) {
                add_message(sides, e.what());
            }
        }
    }
    if (!student_ran) {  // the reference alone, beside the message
        output.clear();
        if (grade(true, output) != 0) add_message(sides, last_lines(output, 10));
    }
    // The render cases in order; the first whose traces differ is shown (else the first).
    std::vector<fs::path> cases;
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(temp, ec)) {
        const std::string n = f.path().filename().string();
        if (n.size() > 18 && n.ends_with(".reference.sltrace")) cases.push_back(f.path());
    }
    std::sort(cases.begin(), cases.end());
    if (cases.empty()) {
        add_message(sides, pick(lang, "no render was traced for exercise ",
                                "演習の描画をトレースできなかった: ") +
                               entry->name);
        return sides;
    }
    const auto student_of = [](const fs::path& reference) {
        std::string s = reference.string();
        return s.substr(0, s.size() - 18) + ".student.sltrace";
    };
    fs::path chosen = cases.front();
    for (const fs::path& c : cases) {
        if (!fs::exists(student_of(c))) continue;
        try {
            if (compare_traces(formats::read_trace(c), formats::read_trace(student_of(c)))) {
                chosen = c;
                break;
            }
        } catch (const InputError&) {
        }
    }
    // "edge_I-1-single_triangle.reference.sltrace" → "single_triangle"
    std::string scene = chosen.filename().string();
    scene = scene.substr(0, scene.size() - 18);
    scene = scene.substr(std::min(scene.size(), scene.find('-', entry->name.size() + 1) + 1));
    sides.reference = chosen.string();
    sides.reference_label = pick(lang, "reference", "参照解") + " · " + entry->name +
                            " · lessons/scenes/" + scene + ".json";
    if (student_ran && fs::exists(student_of(chosen))) {
        sides.student = student_of(chosen);
        sides.student_label = pick(lang, "yours", "あなたの関数") + " · " +
                              (a.module.empty() ? (fs::path(a.dir) / entry->starter).string()
                                                : fs::path(a.module).filename().string()) +
                              (a.variant.empty() ? "" : " (" + a.variant + ")");
    } else if (student_ran) {
        add_message(sides, pick(lang, "your render did not finish: the reference is shown alone",
                                "あなたの関数での描画が終わらなかったので参照解だけを表示"));
    }
    return sides;
}

// --screenshot may replace no file the window reads: FILE and --compare (a scene's OBJ files
// too), the lesson, its scene and the progress file, the student's exercise files
// (input_files.h). Said before any window opens. The files are read here only to learn what
// they name; the window reads them again and says what is wrong with them.
void refuse_screenshot_over_inputs(const std::string& screenshot,
                                   const std::vector<std::string>& opened,
                                   const std::string& lesson, const std::string& exercise_dir) {
    if (screenshot.empty()) return;
    for (const std::string& f : opened) {
        formats::note_input(f, "a file the window opens");
        if (fs::path(f).extension() != ".json") continue;
        try {
            (void)formats::load_scene(f);
        } catch (const InputError&) {
        }
    }
    if (!lesson.empty()) {
        formats::note_input(lesson, "the lesson file");
        formats::note_input(course::progress_file(), "the progress file");
        try {
            (void)course::load_lesson(lesson, false);
        } catch (const InputError&) {
        }
    }
    if (!exercise_dir.empty()) note_student_sources(exercise_dir);
    formats::refuse_overwriting_input(screenshot, "--screenshot");
}
#endif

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
        std::string compare;
        bool first_difference = false;
        bool present = false;
        ExerciseArgs exercise;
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
    sub->add_option("--compare", opt->compare,
                    "A second trace (or scene) beside FILE: both step together, the pixels that "
                    "differ marked, and the first difference one key away (D)");
    sub->add_flag("--first-difference", opt->first_difference,
                  "Side by side: start at the first difference (the D key)");
    sub->add_option("--exercise", opt->exercise.name,
                    "Open an exercise side by side: the reference's render of its lesson scene and "
                    "yours (your file in --dir built as `shadelab grade` builds it)");
    sub->add_option("--dir", opt->exercise.dir,
                    "With --exercise: your exercises' directory (default: my-exercises)");
    sub->add_option("--module", opt->exercise.module,
                    "With --exercise: an already built module (.so) instead of building --dir");
    sub->add_option("--variant", opt->exercise.variant,
                    "With --exercise --module: the module's variant (the test suite's modules)");
    sub->add_option("--time-limit", opt->exercise.time_limit,
                    "With --exercise: seconds your render may run (default 10)")
        ->check(CLI::Range(0.1, 600.0));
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
    sub->add_flag("--present", opt->present,
                  "Presentation mode: the canvas and the current step's formula, large, in one "
                  "language, with a thin timeline (the P key; Page Down / Page Up step)");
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
        // The options as typed values, parsed once here (CLI11 has checked each name).
        if (!opt->grain.empty()) o.grain = app::parse_grain(opt->grain);
        if (!opt->view.empty()) o.view = app::parse_player_view(opt->view);
        if (!opt->shading.empty())
            o.shading = opt->shading == "flat"    ? ShadingMode::Flat
                        : opt->shading == "phong" ? ShadingMode::Phong
                                                  : ShadingMode::Gouraud;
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
            o.inspect = glm::ivec2(x, y);
        }
        o.first_difference = opt->first_difference;
        o.present = opt->present;
        refuse_screenshot_over_inputs(
            opt->screenshot, {opt->file, opt->compare, opt->exercise.module}, opt->lesson,
            opt->exercise.name.empty() || !opt->exercise.module.empty() ? "" : opt->exercise.dir);
        std::unique_ptr<TempDir> temp;  // the exercise's traces, while the window is open
        if (!opt->exercise.name.empty()) {
            if (!opt->file.empty() || !opt->compare.empty())
                throw InputError(ErrorCode::BadArgument, "--exercise",
                                 "opens its own traces: give no FILE and no --compare with it");
            const Language lang = parse_language(opt->lang).value_or(Language::JapaneseEnglish);
            temp = std::make_unique<TempDir>();
            const Sides sides = exercise_sides(opt->exercise, lang, temp->path);
            o.open = sides.reference;
            o.compare = sides.student;
            o.open_label = sides.reference_label;
            o.compare_label = sides.student_label;
            o.graded = true;
            o.message = sides.message;
            if (o.open.empty() && o.message.empty()) o.message = "--exercise: nothing to open";
        } else if (!opt->compare.empty()) {
            if (opt->file.empty())
                throw InputError(ErrorCode::BadArgument, "--compare",
                                 "needs FILE: shadelab app A.sltrace --compare B.sltrace");
            o.compare = opt->compare;
        }
        o.language = parse_language(opt->lang).value_or(Language::JapaneseEnglish);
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
