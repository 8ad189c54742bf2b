# shadelab::course: lesson files, their steps and questions. + nlohmann_json; no window.
add_library(shadelab_course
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
    src/object_derivation.cpp
    src/step_view.cpp
    src/progress.cpp
    src/concealment.cpp
    src/step_text.cpp
)
add_library(shadelab::course ALIAS shadelab_course)
target_include_directories(shadelab_course PUBLIC include)
target_link_libraries(shadelab_course PUBLIC shadelab::algorithms shadelab::formats
                      PRIVATE nlohmann_json::nlohmann_json shadelab_warnings)
