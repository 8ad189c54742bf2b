# libFuzzer targets for the six readers (opt-in: -DSHADELAB_BUILD_FUZZERS=ON, clang only).
# scripts/fuzz.sh configures build/fuzz with clang and runs one target; docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHADELAB_BUILD_FUZZERS needs clang (libFuzzer): "
                        "configure with CC=clang CXX=clang++, or run scripts/fuzz.sh")
endif()

set(SHADELAB_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
# The readers and everything they call are instrumented too (coverage and sanitizers), not
# only the entry points: the flags go to every target of this build.
foreach(lib shadelab_algorithms shadelab_formats shadelab_course shadelab_figures)
    if(TARGET ${lib})
        target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                              -fno-sanitize-recover=undefined
                                              -fno-omit-frame-pointer)
    endif()
endforeach()

foreach(target fuzz_scene fuzz_obj fuzz_trace)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE shadelab::formats shadelab_warnings)
    target_compile_options(${target} PRIVATE ${SHADELAB_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE ${SHADELAB_FUZZ_FLAGS})
endforeach()
target_compile_definitions(fuzz_scene PRIVATE
    SHADELAB_FUZZ_OBJ_DIR="${PROJECT_SOURCE_DIR}/tests/formats/data")
add_executable(fuzz_lesson fuzz_lesson.cpp)
target_link_libraries(fuzz_lesson PRIVATE shadelab::course shadelab_warnings)
target_compile_options(fuzz_lesson PRIVATE ${SHADELAB_FUZZ_FLAGS})
target_link_options(fuzz_lesson PRIVATE ${SHADELAB_FUZZ_FLAGS})
target_compile_definitions(fuzz_lesson PRIVATE
    SHADELAB_FUZZ_LESSON_DIR="${PROJECT_SOURCE_DIR}/lessons/lessons")
add_executable(fuzz_progress fuzz_progress.cpp)
target_link_libraries(fuzz_progress PRIVATE shadelab::course shadelab_warnings)
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_spec PRIVATE shadelab::figures shadelab_warnings)
foreach(target fuzz_progress fuzz_spec)
    target_compile_options(${target} PRIVATE ${SHADELAB_FUZZ_FLAGS})
    target_link_options(${target} PRIVATE ${SHADELAB_FUZZ_FLAGS})
endforeach()
# scripts/fuzz.sh renders the trace seeds with the command line of this build: it links the
# instrumented libraries, so it needs the sanitizer runtimes too.
if(TARGET shadelab)
    target_link_options(shadelab PRIVATE -fsanitize=address,undefined)
endif()
