# shadelab::app: the Dear ImGui visualizer. + ImGui 1.86, OpenGL; on the desktop SDL2,
# fontconfig, stb (shadelab_app); in the browser WebGL 2 through Emscripten (shadelab_web).
# One set of panels, two frame loops: app.cpp (SDL2) and app_web.cpp (html5.h).
set(shadelab_app_shared
    src/app_bench.cpp
    src/app_keys.cpp
    src/app_launch.cpp
    src/app_menus.cpp
    src/bookmark_panel.cpp
    src/bookmarks.cpp
    src/explorer.cpp
    src/explorer_panel.cpp
    src/font_atlas.cpp
    src/gpu_opengl.cpp
    src/label_layout.cpp
    src/labels.cpp
    src/layout_probe.cpp
    src/lesson_panel.cpp
    src/lesson_course.cpp
    src/open_dialog.cpp
    src/text_log.cpp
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
    src/side_by_side.cpp
    src/text_wrap.cpp
    src/wrap_cache.cpp
    src/frame_wrap.cpp
    src/web_address.cpp
)
if(EMSCRIPTEN)
    include(web/web.cmake)
    return()
endif()
add_library(shadelab_app ${shadelab_app_shared}
    src/app.cpp
    src/fonts.cpp
    src/screenshot.cpp
)
add_library(shadelab::app ALIAS shadelab_app)
target_include_directories(shadelab_app PUBLIC include)
target_link_libraries(shadelab_app PUBLIC shadelab::algorithms shadelab::formats shadelab::course
                      PRIVATE PkgConfig::IMGUI PkgConfig::SDL2 PkgConfig::FREETYPE
                              PkgConfig::FONTCONFIG PkgConfig::STB OpenGL::GL ${CMAKE_DL_LIBS}
                              shadelab_warnings)
