# shadelab::lessons: lesson files, their steps and questions. + nlohmann_json; no window.
add_library(shadelab_lessons
    src/lesson_file.cpp
    src/question.cpp
    src/progress.cpp
)
add_library(shadelab::lessons ALIAS shadelab_lessons)
target_include_directories(shadelab_lessons PUBLIC include)
target_link_libraries(shadelab_lessons PUBLIC shadelab::algorithms shadelab::formats
                      PRIVATE nlohmann_json::nlohmann_json shadelab_warnings)
