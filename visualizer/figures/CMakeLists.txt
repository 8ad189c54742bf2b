# shadelab::figures: the lecture's figures drawn from scenes and traces with Cairo and Pango.
# + cairo (PDF, SVG, PNG), pangocairo, fontconfig, giflib; never SDL or ImGui.
pkg_check_modules(FIGURES_DEPS REQUIRED IMPORTED_TARGET pangocairo cairo-pdf cairo-svg cairo-png
                  fontconfig)
find_package(GIF REQUIRED)   # libgif-dev
add_library(shadelab_figures
    src/canvas.cpp
    src/figure.cpp
    src/fig_scanline.cpp
    src/fig_averaging.cpp
    src/fig_models.cpp
    src/fig_renders.cpp
    src/fig_gouraud_phong.cpp
    src/fig_scaling.cpp
    src/fig_lesson.cpp
    src/fig_lesson_text.cpp
    src/fig_lesson_picture.cpp
    src/fig_lesson_shows.cpp
    src/fig_lesson_slides.cpp
    src/fig_lesson_question.cpp
    src/gif.cpp
    src/spec.cpp
    src/index.cpp
)
add_library(shadelab::figures ALIAS shadelab_figures)
target_include_directories(shadelab_figures PUBLIC include)
target_link_libraries(shadelab_figures PUBLIC shadelab::algorithms shadelab::formats shadelab::course
                      PRIVATE PkgConfig::FIGURES_DEPS GIF::GIF nlohmann_json::nlohmann_json
                              shadelab_warnings)
