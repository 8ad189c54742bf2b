# shadelab::formats: scene, OBJ, trace and image files. + nlohmann_json, tinyobjloader, stb,
# libzstd (the trace file's sections).
if(NOT TARGET PkgConfig::ZSTD)  # the web build makes its own (cmake/web.cmake)
    pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)  # libzstd-dev
endif()
add_library(shadelab_formats
    src/scene_file.cpp
    src/obj_file.cpp
    src/trace_file.cpp
    src/trace_json.cpp
    src/image_file.cpp
    src/read_file.cpp
    src/output_file.cpp
    src/live_temporaries.cpp
    src/input_files.cpp
    src/project_files.cpp
    src/display_text.cpp
    src/json_reader.cpp
)
add_library(shadelab::formats ALIAS shadelab_formats)
target_include_directories(shadelab_formats PUBLIC include)
# nlohmann_json is public: json_reader.h, the shared JSON reading, is written in its terms.
target_link_libraries(shadelab_formats PUBLIC shadelab::algorithms nlohmann_json::nlohmann_json
                      PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB PkgConfig::ZSTD
                              shadelab_warnings)
# project_files.cpp: the source tree's lessons/, for inputs given as "lessons/…" anywhere.
target_compile_definitions(shadelab_formats PRIVATE SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
