# shadelab_add_exercise(NAME SOURCE): the student's SOURCE for exercise NAME, with the
# exercise's bind.cpp, as the module NAME.so that `shadelab-grader --module` loads.
# It is built against GLM and the contract's types only: the library's formulas are the
# grader's, not in its include path, and not linked in (--no-undefined says so at link time).
function(shadelab_add_exercise name source)
    set(bind ${SHADELAB_EXERCISES_SOURCE_DIR}/${name}/bind.cpp)
    if(NOT EXISTS ${bind})
        message(STATUS "ShadeLab: ${source} is not an exercise (no lessons/exercises/${name}/); skipped")
        return()
    endif()
    add_library(${name} MODULE ${source} ${bind})
    target_link_libraries(${name} PRIVATE ShadeLab::exercise)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
    set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                          ${CMAKE_BINARY_DIR}/modules)
endfunction()

# Every NAME.cpp of the directory that names an exercise.
function(shadelab_add_exercises_in dir)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    foreach(source ${sources})
        get_filename_component(name ${source} NAME_WE)
        shadelab_add_exercise(${name} ${source})
    endforeach()
endfunction()
