#render : reads sim snapshots; the only folder that will include VTK.
add_library(render STATIC palette.cpp)
    target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(render PUBLIC sim PRIVATE fluidbed_warnings)
