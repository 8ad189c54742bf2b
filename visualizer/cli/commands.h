// The subcommands of `shadelab`, one registration function per file.
#pragma once

#include <CLI/CLI.hpp>

namespace shadelab::cli {

void add_scene_command(CLI::App& app);  // cmd_scene.cpp: scene check
void add_shade_command(CLI::App& app);  // cmd_shade.cpp: the local-model calculator
void add_app_command(CLI::App& app);    // cmd_app.cpp: open the visualizer

}  // namespace shadelab::cli
