# shadelab: the command line. Links the modules; holds no algorithm of its own.
add_executable(shadelab
    main.cpp
    cmd_scene.cpp
    cmd_shade.cpp
    cmd_app.cpp
    cmd_render.cpp
    cmd_trace.cpp
    cmd_bench.cpp
    cmd_lesson.cpp
    cmd_figure.cpp
    cmd_pathtrace.cpp
    options.cpp
    cmd_grade.cpp
)
target_link_libraries(shadelab PRIVATE shadelab::algorithms shadelab::formats shadelab::lessons shadelab::figures
                      CLI11::CLI11
                      $<$<BOOL:${SHADELAB_BUILD_APP}>:shadelab::app> shadelab_warnings)
target_compile_definitions(shadelab PRIVATE
    SHADELAB_HAVE_APP=$<BOOL:${SHADELAB_BUILD_APP}>
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# grade and exercise run the grader and read the exercises' package (lessons/exercises).
target_link_libraries(shadelab PRIVATE shadelab_exercise_results)
target_compile_definitions(shadelab PRIVATE
    SHADELAB_GRADER="$<TARGET_FILE:shadelab_grader>"
    SHADELAB_EXERCISES_PACKAGE="${PROJECT_BINARY_DIR}/exercises-package")
add_dependencies(shadelab shadelab_grader)
