# shadelab::formats: scene, OBJ (later lesson and trace) files. + nlohmann_json, tinyobjloader.
add_library(shadelab_formats
    src/scene_file.cpp
    src/obj_file.cpp
)
add_library(shadelab::formats ALIAS shadelab_formats)
target_include_directories(shadelab_formats PUBLIC include)
target_link_libraries(shadelab_formats PUBLIC shadelab::algorithms
                      PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader shadelab_warnings)
