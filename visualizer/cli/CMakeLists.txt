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
target_link_libraries(shadelab PRIVATE shadelab::algorithms shadelab::formats shadelab::course shadelab::figures
                      CLI11::CLI11
                      $<$<BOOL:${SHADELAB_BUILD_APP}>:shadelab::app> shadelab_warnings)
target_compile_definitions(shadelab PRIVATE
    SHADELAB_HAVE_APP=$<BOOL:${SHADELAB_BUILD_APP}>
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The commands compiled in two batches of seven files: each file includes CLI11, whose inline
# functions every file would otherwise compile again (about 6 s of CPU each).
set_target_properties(shadelab PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# grade, exercise and app --exercise run the grader (visualizer/grading): build it first.
target_link_libraries(shadelab PRIVATE shadelab::grading)
add_dependencies(shadelab shadelab_grader)
