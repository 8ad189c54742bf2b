# shadelab::formats: scene, OBJ, trace and image files. + nlohmann_json, tinyobjloader, stb,
# libzstd (the trace file's sections).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # libzstd-dev
add_library(shadelab_formats
    src/scene_file.cpp
    src/obj_file.cpp
    src/trace_file.cpp
    src/trace_json.cpp
    src/image_file.cpp
    src/read_file.cpp
    src/output_file.cpp
    src/display_text.cpp
)
add_library(shadelab::formats ALIAS shadelab_formats)
target_include_directories(shadelab_formats PUBLIC include)
target_link_libraries(shadelab_formats PUBLIC shadelab::algorithms
                      PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
                              PkgConfig::STB PkgConfig::ZSTD shadelab_warnings)
