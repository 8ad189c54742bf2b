// shadelab: the command line. Each subcommand lives in its own cmd_*.cpp; bad input
// (shadelab::InputError) is printed as "shadelab: place: message" with exit status 1.
#include <cstdio>
#include <exception>

#include <malloc.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "shadelab/error.h"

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
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const shadelab::InputError& e) {
        std::fprintf(stderr, "shadelab: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
