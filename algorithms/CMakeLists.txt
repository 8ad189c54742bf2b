# shadelab::algorithms: the instrumented rasterizer's core. GLM and the standard library only.
add_library(shadelab_algorithms
    src/error.cpp
    src/language.cpp
    src/geometry.cpp
    src/normals.cpp
    src/lighting.cpp
    src/scene.cpp
    src/steps.cpp
    src/raster.cpp
    src/raster/frame.cpp
    src/raster/shadow_maps.cpp
    src/raster/clipping.cpp
    src/raster/scanline.cpp
    src/raster/phong_lanes.cpp
    src/raster/workers.cpp
    src/trace.cpp
    src/trace_query.cpp
    src/trace_validate.cpp
    src/trace_recorder.cpp
    src/step_names.cpp
    src/derivation.cpp
    src/trace_compare.cpp
    src/formula.cpp
    src/formula_table.cpp
    src/path_trace.cpp
)
add_library(shadelab::algorithms ALIAS shadelab_algorithms)
target_include_directories(shadelab_algorithms PUBLIC include)
target_link_libraries(shadelab_algorithms PUBLIC glm::glm PRIVATE shadelab_warnings)
# -O3 lets the vectoriser use SIMD lanes for the batched Phong lighting (phong_lanes.cpp); the
# rest of the rasterizer gets it too, as it had when it was one file. What the inner loops call
# per pixel is in their own file or a header (phong_span sits beside draw_span in
# scanline.cpp), so no link-time optimisation is needed: every program linking the library
# links machine code, and none optimises the whole library again at its link.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
    set_source_files_properties(src/raster.cpp src/raster/frame.cpp src/raster/shadow_maps.cpp
                                src/raster/clipping.cpp src/raster/scanline.cpp
                                src/raster/phong_lanes.cpp PROPERTIES COMPILE_OPTIONS -O3)
endif()
# No fused multiply-add: a shared edge must give the same bits from both triangles.
target_compile_options(shadelab_algorithms PUBLIC -ffp-contract=off)
# Square roots set no errno (nothing here reads it) and floating-point operations raise no
# traps (none is ever enabled). Neither changes a bit of any result; both let the lanes' loops
# (phong_lanes.cpp) become SIMD operations, where a choice between two values would otherwise
# stay a branch per lane.
target_compile_options(shadelab_algorithms PRIVATE -fno-math-errno -fno-trapping-math)
