# app/ui: the interactive application (`fluidbed ui`, `fluidbed bench ui`): the simulation thread's
# runner, the window and its frame, panels, charts, layout, scripts and lessons. The only room that
# links Dear ImGui and GLFW.
add_library(fluidbed_ui STATIC
  bench.cpp
  charts.cpp
  layout.cpp
  panels.cpp
  runner.cpp
  script.cpp
  platform.cpp
  view_renderer.cpp
  window.cpp
)
include(${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)
fluidbed_embed_text(fluidbed_ui ${PROJECT_SOURCE_DIR}/assets/ui/layout.toml default_ui_layout_toml
                    app)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's 1.86: one libimgui.a with backends
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
target_link_libraries(fluidbed_ui
  PUBLIC fluidbed_run PkgConfig::IMGUI
  PRIVATE PkgConfig::GLFW fluidbed_warnings ${CMAKE_DL_LIBS})
