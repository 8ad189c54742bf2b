# shadelab_bench: Google Benchmark figures (never timed assertions in tests).
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
# gl_reference.cpp is a program of its own (below), not a part of the Google Benchmark binary.
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/gl_reference.cpp)
if(sources)
    add_executable(shadelab_bench ${sources})
    target_link_libraries(shadelab_bench PRIVATE shadelab::algorithms shadelab::formats
                          benchmark::benchmark shadelab_warnings)
    target_compile_definitions(shadelab_bench PRIVATE SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# shadelab_gl_reference: Mesa's llvmpipe (or whatever OpenGL the context gets) drawing the same
# view, so `shadelab bench` has a yardstick measured on the same machine at the same moment.
# It needs SDL2 and OpenGL, which only the app's build finds.
if(SHADELAB_BUILD_APP)
    add_executable(shadelab_gl_reference gl_reference.cpp)
    target_link_libraries(shadelab_gl_reference PRIVATE shadelab::algorithms shadelab::formats
                          CLI11::CLI11 PkgConfig::SDL2 OpenGL::GL shadelab_warnings)
endif()
