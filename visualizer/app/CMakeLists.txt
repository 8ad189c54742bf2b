# shadelab::app: the SDL2 + Dear ImGui visualizer. + SDL2, ImGui 1.86, OpenGL, fontconfig, stb.
add_library(shadelab_app
    src/app.cpp
    src/app_bench.cpp
    src/app_keys.cpp
    src/app_launch.cpp
    src/app_menus.cpp
    src/explorer.cpp
    src/explorer_panel.cpp
    src/font_atlas.cpp
    src/fonts.cpp
    src/gpu_opengl.cpp
    src/label_layout.cpp
    src/labels.cpp
    src/layout_probe.cpp
    src/lesson_panel.cpp
    src/player.cpp
    src/player_canvas.cpp
    src/player_formula_panel.cpp
    src/player_pair_view.cpp
    src/player_panel.cpp
    src/player_seek.cpp
    src/player_side_views.cpp
    src/player_timeline.cpp
    src/player_widgets.cpp
    src/player_window.cpp
    src/presentation.cpp
    src/screenshot.cpp
    src/side_by_side.cpp
    src/text_wrap.cpp
)
add_library(shadelab::app ALIAS shadelab_app)
target_include_directories(shadelab_app PUBLIC include)
target_link_libraries(shadelab_app PUBLIC shadelab::algorithms shadelab::formats shadelab::course
                      PRIVATE PkgConfig::IMGUI PkgConfig::SDL2 PkgConfig::FREETYPE
                              PkgConfig::FONTCONFIG PkgConfig::STB OpenGL::GL ${CMAKE_DL_LIBS}
                              shadelab_warnings)
