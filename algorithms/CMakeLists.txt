# shadelab::algorithms: the instrumented rasterizer's core. GLM and the standard library only.
add_library(shadelab_algorithms
    src/error.cpp
    src/geometry.cpp
    src/normals.cpp
    src/lighting.cpp
    src/scene.cpp
    src/formula.cpp
)
add_library(shadelab::algorithms ALIAS shadelab_algorithms)
target_include_directories(shadelab_algorithms PUBLIC include)
target_link_libraries(shadelab_algorithms PUBLIC glm::glm PRIVATE shadelab_warnings)
