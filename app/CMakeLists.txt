# The `vfd` command line. Each subcommand lives in its own cmd_<name>.cpp and
# registers itself (see cli_common.hpp); add new ones to this list.
add_executable(vfd
  main.cpp
  cli_common.cpp
  design_run.cpp
  cmd_design.cpp
  cmd_demo.cpp
)
target_link_libraries(vfd PRIVATE vfd_core CLI11::CLI11)
target_compile_definitions(vfd PRIVATE VFD_VERSION="${PROJECT_VERSION}")
vfd_warnings(vfd)

# vfd paint (painterly rendering, issue 6).
if(TARGET vfd_painterly)
  target_sources(vfd PRIVATE cmd_paint.cpp paint_run.cpp)
  target_link_libraries(vfd PRIVATE vfd_painterly)
endif()
