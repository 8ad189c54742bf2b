# The web build's dependencies (scripts/web.sh configures it with emcmake): the same headers
# the desktop uses (GLM, nlohmann-json, stb, tinyobjloader from Debian's /usr/include), and
# what has no WebAssembly package, built from Debian's own source packages that
# scripts/web.sh unpacks under build/ (Dear ImGui 1.86, zstd). The targets keep the names
# the modules link, so their CMakeLists are the desktop's.
set(SHADELAB_WEB_IMGUI_DIR "" CACHE PATH "Dear ImGui's sources (apt-get source imgui)")
set(SHADELAB_WEB_ZSTD_DIR "" CACHE PATH "zstd's sources (apt-get source libzstd)")
foreach(dir IMGUI ZSTD)
    if(NOT EXISTS "${SHADELAB_WEB_${dir}_DIR}")
        message(FATAL_ERROR "SHADELAB_WEB_${dir}_DIR is not set or missing; run scripts/web.sh")
    endif()
endforeach()

# Debian's headers, one folder each: never the whole /usr/include (the host's C library).
set(host_include "${CMAKE_BINARY_DIR}/host-include")
file(MAKE_DIRECTORY "${host_include}")
foreach(entry glm nlohmann stb tiny_obj_loader.h)
    if(NOT EXISTS "${host_include}/${entry}")
        file(CREATE_LINK "/usr/include/${entry}" "${host_include}/${entry}" SYMBOLIC)
    endif()
endforeach()

add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE "${host_include}")
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE "${host_include}")

# The implementations Debian ships compiled (libstb, libtinyobjloader), compiled here.
set(impl "${CMAKE_BINARY_DIR}/web-implementations")
# (written only when they change, so that a new configure rebuilds nothing)
file(CONFIGURE OUTPUT "${impl}/stb.c"
     CONTENT "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb_image_write.h>\n")
file(CONFIGURE OUTPUT "${impl}/tinyobjloader.cpp"
     CONTENT "#define TINYOBJLOADER_IMPLEMENTATION\n#include <tiny_obj_loader.h>\n")
enable_language(C)
add_library(web_stb STATIC "${impl}/stb.c")
target_include_directories(web_stb SYSTEM PUBLIC "${host_include}/stb")
add_library(PkgConfig::STB ALIAS web_stb)
add_library(web_tinyobjloader STATIC "${impl}/tinyobjloader.cpp")
target_include_directories(web_tinyobjloader SYSTEM PUBLIC "${host_include}")
add_library(tinyobjloader::tinyobjloader ALIAS web_tinyobjloader)

# zstd: the library's C files (no assembly, no threads, no legacy formats).
file(GLOB zstd_sources "${SHADELAB_WEB_ZSTD_DIR}/lib/common/*.c"
     "${SHADELAB_WEB_ZSTD_DIR}/lib/compress/*.c" "${SHADELAB_WEB_ZSTD_DIR}/lib/decompress/*.c")
add_library(web_zstd STATIC ${zstd_sources})
target_include_directories(web_zstd SYSTEM PUBLIC "${SHADELAB_WEB_ZSTD_DIR}/lib")
target_compile_definitions(web_zstd PRIVATE ZSTD_DISABLE_ASM ZSTD_LEGACY_SUPPORT=0)
add_library(PkgConfig::ZSTD ALIAS web_zstd)

# Dear ImGui: the core and the OpenGL 3 backend on WebGL 2 (OpenGL ES 3). The test engine's
# item hooks are on: app_web.cpp records each widget's label and place for the page's tests.
set(d "${SHADELAB_WEB_IMGUI_DIR}")
add_library(web_imgui STATIC "${d}/imgui.cpp" "${d}/imgui_draw.cpp" "${d}/imgui_tables.cpp"
            "${d}/imgui_widgets.cpp" "${d}/backends/imgui_impl_opengl3.cpp")
target_include_directories(web_imgui SYSTEM PUBLIC "${d}")
target_compile_definitions(web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_ENABLE_TEST_ENGINE)
add_library(PkgConfig::IMGUI ALIAS web_imgui)
