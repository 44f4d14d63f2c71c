# The `vfd` command line. Each subcommand lives in its own cmd_<name>.cpp and
# registers itself (see cli_common.hpp); add new ones to the vfd list below.
# The shared pieces are a static library so that tests can link them.
add_library(vfd_cli STATIC
  cli_common.cpp
  design_run.cpp
)
target_include_directories(vfd_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vfd_cli PUBLIC vfd_core vfd_images vfd_render CLI11::CLI11)
target_compile_definitions(vfd_cli PRIVATE VFD_VERSION="${PROJECT_VERSION}")
vfd_warnings(vfd_cli)

add_executable(vfd
  main.cpp
  cmd_demo.cpp
  cmd_design.cpp
  demo_design.cpp
)
target_link_libraries(vfd PRIVATE vfd_cli)
# Default root of the bundled samples for `vfd demo` (override with --samples).
target_compile_definitions(vfd PRIVATE VFD_SAMPLES_ROOT="${CMAKE_SOURCE_DIR}")
vfd_warnings(vfd)

# vfd paint (painterly rendering, issue 6).
if(TARGET vfd_painterly)
  target_sources(vfd PRIVATE cmd_paint.cpp paint_demo.cpp paint_run.cpp)
  target_link_libraries(vfd PRIVATE vfd_painterly)
endif()
