// shadelab: the command line. Each subcommand lives in its own cmd_*.cpp; bad input
// (shadelab::InputError) is printed as "shadelab: place: message" with exit status 1.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <malloc.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "shadelab/error.h"
#include "shadelab/formats/project_files.h"

namespace {

// The lessons of this checkout from any directory: for render, bench, scene check and figure, an
// input path "lessons/…" that does not exist in the working directory is read from the
// source tree's lessons/ (formats::resolve_input_path, the rule the app's File → Open also
// follows; so `shadelab render lessons/scenes/four_spheres.json …` works anywhere, and
// `shadelab app --lesson lessons/…` too). So are "tests/…" (the test data the docs check, e.g.
// `lesson check tests/course/data/guide_lesson.json`) and "build/…" (a module of the preset's
// build, `app --exercise edge_I --module build/default/tests/…`). Outputs (--out, -o, --trace,
// --screenshot) are never redirected.
std::vector<std::string> with_lessons_found(int argc, char** argv) {
    std::vector<std::string> args(argv, argv + argc);
    if (argc < 2) return args;
    const std::string_view command = args[1];
    if (command != "render" && command != "bench" && command != "scene" && command != "lesson" &&
        command != "figure" && command != "pathtrace" && command != "app")
        return args;
    for (std::size_t i = 2; i < args.size(); ++i) {
        const std::string_view before = args[i - 1];
        if (before == "--out" || before == "-o" || before == "--trace" || before == "--image" ||
            before == "--local" || before == "--screenshot")
            continue;
        args[i] = shadelab::formats::resolve_input_path(args[i]);
    }
    return args;
}

}  // namespace

int main(int argc, char** argv) {
    // Keep freed memory for reuse instead of handing it back to the system: every frame
    // allocates its shadow maps and trace buffers anew, and touching fresh pages costs far
    // more than the rendering on some machines (docs/performance.md). glibc only.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    CLI::App app{"ShadeLab: the lecture \"4. Shading\", step by step"};
    app.require_subcommand(1);
    shadelab::cli::add_app_command(app);
    shadelab::cli::add_scene_command(app);
    shadelab::cli::add_shade_command(app);
    shadelab::cli::add_render_command(app);
    shadelab::cli::add_trace_command(app);
    shadelab::cli::add_bench_command(app);
    shadelab::cli::add_lesson_command(app);
    shadelab::cli::add_figure_command(app);
    shadelab::cli::add_grade_command(app);
    shadelab::cli::add_exercise_command(app);
    shadelab::cli::add_pathtrace_command(app);
    const std::vector<std::string> args = with_lessons_found(argc, argv);
    std::vector<const char*> arg_pointers;
    for (const std::string& a : args) arg_pointers.push_back(a.c_str());
    try {
        app.parse(argc, arg_pointers.data());
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const shadelab::InputError& e) {
        std::fprintf(stderr, "shadelab: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        // A reader names the file and section it ran out of memory in (InputError); anything
        // else still says which command could not find the memory, as a limit, not a bug.
        const auto commands = app.get_subcommands();
        std::fprintf(stderr,
                     "shadelab: %s: out of memory: the input needs more memory than this machine "
                     "has free\n",
                     commands.empty() ? "shadelab" : commands.front()->get_name().c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
