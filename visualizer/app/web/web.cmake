# shadelab_web: the page's program (app_web.cpp and the panels both platforms share), with
# the shipped lessons, scenes, models and the fonts packaged beside it (shadelab.data).
# Included by this folder's CMakeLists.txt when Emscripten builds (cmake/web.cmake).
add_executable(shadelab_web ${shadelab_app_shared} src/app_web.cpp)
set_target_properties(shadelab_web PROPERTIES OUTPUT_NAME shadelab SUFFIX ".js")
target_include_directories(shadelab_web PRIVATE include)
target_link_libraries(shadelab_web PRIVATE shadelab::algorithms shadelab::formats
                      shadelab::course PkgConfig::IMGUI nlohmann_json::nlohmann_json
                      shadelab_warnings)
# Exceptions are the project's errors (InputError): thrown and caught, as on the desktop
# (Emscripten's JavaScript-based ones: Debian's build has no wasm-exception libraries). Dear
# ImGui throws none and none passes through it: it is built without.
target_compile_options(shadelab_web PRIVATE -fexceptions)
foreach(t shadelab_algorithms shadelab_formats shadelab_course web_tinyobjloader)
    target_compile_options(${t} PRIVATE -fexceptions)
endforeach()
set(data "${PROJECT_SOURCE_DIR}/lessons")
set(font_ja /usr/share/fonts/opentype/ipaexfont-gothic/ipaexg.ttf)
set(font_symbols /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
target_link_options(shadelab_web PRIVATE
    -fexceptions
    -sMAX_WEBGL_VERSION=2 -sMIN_WEBGL_VERSION=2
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=134217728
    -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_shadelab_request_dump
    -sENVIRONMENT=web
    "--preload-file=${data}/lessons@/lessons/lessons"
    "--preload-file=${data}/scenes@/lessons/scenes"
    "--preload-file=${data}/models@/lessons/models"
    "--preload-file=${font_ja}@/fonts/ipaexg.ttf"
    "--preload-file=${font_symbols}@/fonts/DejaVuSans.ttf")
set_property(TARGET shadelab_web APPEND PROPERTY LINK_DEPENDS
             ${font_ja} ${font_symbols})
