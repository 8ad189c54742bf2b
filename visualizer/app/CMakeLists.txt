# shadelab::app: the SDL2 + Dear ImGui visualizer. + SDL2, ImGui 1.86, OpenGL, fontconfig.
add_library(shadelab_app
    src/app.cpp
)
add_library(shadelab::app ALIAS shadelab_app)
target_include_directories(shadelab_app PUBLIC include)
target_link_libraries(shadelab_app PUBLIC shadelab::algorithms
                      PRIVATE PkgConfig::IMGUI PkgConfig::SDL2 PkgConfig::FREETYPE
                              PkgConfig::FONTCONFIG OpenGL::GL ${CMAKE_DL_LIBS} shadelab_warnings)
