# render: reads sim snapshots; the only folder that includes VTK or GL. VTK headers stay in the
# .cpp files (pimpl) so that nothing outside render/ pays for them.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms
  FiltersCore FiltersSources FiltersGeometry
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  ImagingCore IOImage IOXML IOXMLParser
  ChartsCore RenderingContext2D RenderingContextOpenGL2)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_library(EGL_LIBRARY EGL REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

add_library(render STATIC
  chart.cpp
  data_file.cpp
  font.cpp
  headless_context.cpp
  image_compare.cpp
  layout.cpp
  offscreen_window.cpp
  palette.cpp
  paraview_script.cpp
  perspective_fit.cpp
  png_file.cpp
  scene.cpp
  scene_parts.cpp
  vtk_export.cpp
  vtk_import.cpp
)
include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)
fluidbed_embed_text(render ${PROJECT_SOURCE_DIR}/assets/palettes/palettes.toml
                    default_palette_toml render)
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(render PRIVATE ${OSMESA_INCLUDE_DIR})
# OSMesa first: its gl* entry points must win symbol lookup over glvnd's libGL (else the image is
# silently black, as measured with Debian 12's Mesa).
target_link_libraries(render
  PUBLIC sim ${OSMESA_LIBRARY} ${EGL_LIBRARY}
  PRIVATE ${VTK_LIBRARIES} fluidbed_warnings)
vtk_module_autoinit(TARGETS render MODULES ${VTK_LIBRARIES})
