# Your exercises: every <exercise>.cpp in this directory (copied here by
# `shadelab exercise start <exercise>`) is built into a module that `shadelab grade` loads.
# `shadelab grade` configures and builds this project for you; to build it yourself:
#   cmake -S . -B build -DShadeLabExercises_DIR=<ShadeLab>/build/default/exercises-package
#   cmake --build build
cmake_minimum_required(VERSION 3.25)
project(shadelab_my_exercises LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Debug)  # quick to build, easy to debug
endif()
find_package(ShadeLabExercises REQUIRED)
shadelab_add_exercises_in(${CMAKE_CURRENT_SOURCE_DIR})
