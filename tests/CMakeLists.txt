# One test executable per module (STYLE.md §5); each links only its module and Catch2.
function(shadelab_add_tests name dir)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    add_executable(${name} main.cpp ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN} Catch2::Catch2 shadelab_warnings)
    target_compile_definitions(${name} PRIVATE
        SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SHADELAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
    catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

shadelab_add_tests(tests_algorithms algorithms shadelab::algorithms)
# nlohmann_json: trace_file_test parses the JSON export (formats keeps it PRIVATE).
shadelab_add_tests(tests_formats formats shadelab::formats nlohmann_json::nlohmann_json)
if(SHADELAB_BUILD_APP)
    shadelab_add_tests(tests_app app shadelab::app)
endif()
