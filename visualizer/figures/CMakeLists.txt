# shadelab::figures: annotated lecture figures (display lists drawn by Cairo/Pango).
file(GLOB sources CONFIGURE_DEPENDS src/*.cpp)
if(sources)
    add_library(shadelab_figures ${sources})
else()
    add_library(shadelab_figures INTERFACE)
endif()
add_library(shadelab::figures ALIAS shadelab_figures)
