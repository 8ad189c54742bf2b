# One test executable per module; each links only its module and Catch2.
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

# End to end through the command line: render a traced triangle, then derive one pixel.
add_test(NAME "shadelab render --trace, then trace show --pixel derives I_p"
         COMMAND sh -c "$<TARGET_FILE:shadelab> render lessons/scenes/single_triangle.json --out \"$1/cli_tri.png\" --trace \"$1/cli_tri.sltrace\" && $<TARGET_FILE:shadelab> trace show \"$1/cli_tri.sltrace\" --pixel 20,14"
                 sh ${PROJECT_BINARY_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("shadelab render --trace, then trace show --pixel derives I_p" PROPERTIES
    PASS_REGULAR_EXPRESSION "I_p = I_a \\(x_b − x_p\\)/\\(x_b − x_a\\) \\+ I_b \\(x_p − x_a\\)/\\(x_b − x_a\\)")
add_test(NAME "shadelab scene check rejects a broken scene naming the place"
         COMMAND sh -c "out=$($<TARGET_FILE:shadelab> scene check tests/formats/data/negative_radius.json 2>&1); code=$?; echo \"$out\"; [ $code -eq 1 ] && echo \"$out\" | grep -q 'negative_radius.json: /objects/[0-9]*/radius: .*expected a number > 0' && echo CHECK-PASSED"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("shadelab scene check rejects a broken scene naming the place" PROPERTIES
    PASS_REGULAR_EXPRESSION "CHECK-PASSED")

# The probing's command-line cases (crash and data-loss findings): tests/formats/cli_probe.sh
# runs one case, checking the exit status and the output.
foreach(probe deep-json render-out-is-scene render-trace-is-scene render-out-is-trace
              export-to-itself full-disk refused-export-keeps-file outputs-replace-whole
              image-format stats-directory index-options)
    add_test(NAME "shadelab probe: ${probe}"
             COMMAND sh tests/formats/cli_probe.sh $<TARGET_FILE:shadelab>
                     ${PROJECT_BINARY_DIR}/test-output/cli-probe ${probe}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
