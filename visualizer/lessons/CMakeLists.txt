# shadelab::lessons: lesson files, their steps and questions. + nlohmann_json; no window.
add_library(shadelab_lessons
    src/lesson_file.cpp
    src/read_step.cpp
    src/read_question.cpp
    src/lesson_check.cpp
    src/step_state.cpp
    src/random_parameters.cpp
    src/answer_sources.cpp
    src/typical_slips.cpp
    src/pose.cpp
    src/grade.cpp
    src/derivation_text.cpp
    src/step_view.cpp
    src/progress.cpp
)
add_library(shadelab::lessons ALIAS shadelab_lessons)
target_include_directories(shadelab_lessons PUBLIC include)
target_link_libraries(shadelab_lessons PUBLIC shadelab::algorithms shadelab::formats
                      PRIVATE nlohmann_json::nlohmann_json shadelab_warnings)
