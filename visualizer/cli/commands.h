// The subcommands of `shadelab`, one registration function per file.
#pragma once

#include <CLI/CLI.hpp>

namespace shadelab::cli {

void add_scene_command(CLI::App& app);   // cmd_scene.cpp: scene check
void add_shade_command(CLI::App& app);   // cmd_shade.cpp: the local-model calculator
void add_app_command(CLI::App& app);     // cmd_app.cpp: open the visualizer
void add_render_command(CLI::App& app);  // cmd_render.cpp: render a scene to PNG (+ trace)
void add_trace_command(CLI::App& app);   // cmd_trace.cpp: trace show / stats / export
void add_bench_command(CLI::App& app);   // cmd_bench.cpp: time the renderer
void add_lesson_command(CLI::App& app);  // cmd_lesson.cpp: lesson list / check / show / answer
void add_figure_command(CLI::App& app);  // cmd_figure.cpp: figure, figures

// cmd_grade.cpp: grade the exercises; exercise list / start.
void add_grade_command(CLI::App& app);
void add_exercise_command(CLI::App& app);
void add_pathtrace_command(
    CLI::App& app);  // cmd_pathtrace.cpp: the rendering equation, Monte Carlo

}  // namespace shadelab::cli
