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
# The fonts cut down to what ShadeLab can show (subset_fonts.py): 6.9 MB of faces become
# about 0.3 MB, and the atlas the first frame builds holds only glyphs that can appear.
set(font_ja /usr/share/fonts/opentype/ipaexfont-gothic/ipaexg.ttf)
set(font_symbols /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
set(fonts_dir "${CMAKE_CURRENT_BINARY_DIR}/fonts")
file(GLOB_RECURSE shown_text CONFIGURE_DEPENDS
     "${data}/*.json" "${data}/*.obj" "${PROJECT_SOURCE_DIR}/visualizer/*.cpp"
     "${PROJECT_SOURCE_DIR}/visualizer/*.h" "${PROJECT_SOURCE_DIR}/algorithms/*.cpp"
     "${PROJECT_SOURCE_DIR}/algorithms/*.h")
add_custom_command(
    OUTPUT "${fonts_dir}/ipaexg.ttf" "${fonts_dir}/DejaVuSans.ttf" "${fonts_dir}/code-points.txt"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${fonts_dir}"
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/web/subset_fonts.py"
            --text "${data}" "${PROJECT_SOURCE_DIR}/visualizer" "${PROJECT_SOURCE_DIR}/algorithms"
            --font "${font_ja}" "${fonts_dir}/ipaexg.ttf"
            --font "${font_symbols}" "${fonts_dir}/DejaVuSans.ttf"
            --list "${fonts_dir}/code-points.txt"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/web/subset_fonts.py" ${font_ja} ${font_symbols}
            ${shown_text}
    COMMENT "Subsetting the page's fonts to the characters ShadeLab shows"
    VERBATIM)
add_custom_target(shadelab_web_fonts DEPENDS "${fonts_dir}/ipaexg.ttf")
add_dependencies(shadelab_web shadelab_web_fonts)
target_link_options(shadelab_web PRIVATE
    -fexceptions
    -sMAX_WEBGL_VERSION=2 -sMIN_WEBGL_VERSION=2
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=134217728
    -sEXPORTED_FUNCTIONS=_main,_malloc,_free,_shadelab_request_dump
    -sENVIRONMENT=web
    "--preload-file=${data}/lessons@/lessons/lessons"
    "--preload-file=${data}/scenes@/lessons/scenes"
    "--preload-file=${data}/models@/lessons/models"
    "--preload-file=${fonts_dir}/ipaexg.ttf@/fonts/ipaexg.ttf"
    "--preload-file=${fonts_dir}/DejaVuSans.ttf@/fonts/DejaVuSans.ttf")
set_property(TARGET shadelab_web APPEND PROPERTY LINK_DEPENDS
             "${fonts_dir}/ipaexg.ttf" "${fonts_dir}/DejaVuSans.ttf")
