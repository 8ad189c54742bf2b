# ShadeLab: an instrumented software rasterizer for the lecture "4. Shading",
# its step-through visualizer, figure exporter and command line.
cmake_minimum_required(VERSION 3.25)
project(ShadeLab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# --- Options -------------------------------------------------------------------------------
option(SHADELAB_BUILD_APP "Build the SDL2 + Dear ImGui visualizer" ON)
option(SHADELAB_BUILD_TESTS "Build the Catch2 test suites" ${PROJECT_IS_TOP_LEVEL})
option(SHADELAB_BUILD_BENCHMARKS "Build the Google Benchmark target" ${PROJECT_IS_TOP_LEVEL})
option(SHADELAB_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

# --- Warnings: one INTERFACE target every module links PRIVATE ----------------------------
add_library(shadelab_warnings INTERFACE)
target_compile_options(shadelab_warnings INTERFACE
    -Wall -Wextra -Wpedantic   # the usual set, kept clean
    -Wshadow                   # a local hiding a member is a classic formula bug
)

# --- The web build (Emscripten, scripts/web.sh): the core, the lessons and the visualizer ----
if(EMSCRIPTEN)
    include(cmake/web.cmake)
    add_subdirectory(algorithms)
    add_subdirectory(visualizer/formats)
    add_subdirectory(visualizer/course)
    add_subdirectory(visualizer/app)       # shadelab_web: the page's program (docs/web.md)
    return()
endif()

# --- Dependencies (Debian 12 packages; scripts/setup.sh installs them) ----------------------
find_package(glm REQUIRED)                     # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED)      # nlohmann-json3-dev
find_package(tinyobjloader REQUIRED)           # libtinyobjloader-dev
find_package(CLI11 REQUIRED)                   # libcli11-dev
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)   # libstb-dev: PNG writing
if(SHADELAB_BUILD_APP)
    pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
    pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)   # 1.86, backends in libimgui.a
    pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
    pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
    find_package(OpenGL REQUIRED)
endif()
if(SHADELAB_BUILD_TESTS)
    find_package(Catch2 2.13 REQUIRED)         # catch2
    include(CTest)
    include(Catch)
endif()
if(SHADELAB_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)           # libbenchmark-dev
endif()

# --- Modules: dependencies point towards algorithms ---------------------------------------
add_subdirectory(algorithms)            # shadelab::algorithms  GLM + std only
add_subdirectory(visualizer/formats)    # shadelab::formats     + JSON, OBJ
add_subdirectory(visualizer/course)    # shadelab::course     + JSON (lesson files)
add_subdirectory(visualizer/figures)    # shadelab::figures     + Cairo, Pango, giflib
if(SHADELAB_BUILD_APP)
    add_subdirectory(visualizer/app)       # shadelab::app      + SDL2, ImGui, GL
endif()
add_subdirectory(visualizer/grading)    # shadelab::grading     + JSON; shadelab-grader + Catch2
add_subdirectory(visualizer/cli)        # shadelab (the command line)
if(SHADELAB_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(SHADELAB_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
if(SHADELAB_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()
