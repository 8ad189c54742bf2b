# shadelab_bench: Google Benchmark figures (never timed assertions in tests).
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
if(sources)
    add_executable(shadelab_bench ${sources})
    target_link_libraries(shadelab_bench PRIVATE shadelab::algorithms shadelab::formats
                          benchmark::benchmark shadelab_warnings)
    target_compile_definitions(shadelab_bench PRIVATE SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
