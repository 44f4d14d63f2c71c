# The `vfd` command line, in two parts:
# - the program `vfd` (main.cpp, front.cpp): parses up to the command name,
#   prints --version and --help, and loads the named command's module;
# - one module per command, libvfd_cmd_<name>.so (vfd_command below), holding
#   the command's cmd_<name>.cpp (its options, registered as cli_common.hpp
#   says, and its work) and the libraries it needs.
# So `vfd --version` and `vfd --help` load no image, solver or GUI library, and
# each command loads only its own.
#
# The shared pieces are a static library so that the modules and the tests
# link them.
add_library(vfd_cli STATIC
  cli_common.cpp
  design_run.cpp
  colour_bytes.cpp
)
target_include_directories(vfd_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vfd_cli PUBLIC vfd_core vfd_images vfd_render CLI11::CLI11)
target_compile_definitions(vfd_cli PRIVATE VFD_VERSION="${PROJECT_VERSION}")
vfd_warnings(vfd_cli)

add_executable(vfd main.cpp front.cpp)
target_include_directories(vfd PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# vfd_core for the module loader and process settings only (--as-needed keeps
# its solver libraries out).
target_link_libraries(vfd PRIVATE vfd_core CLI11::CLI11)
target_compile_definitions(vfd PRIVATE VFD_VERSION="${PROJECT_VERSION}")
vfd_warnings(vfd)

# vfd_command(<name> ORDER <n> SUMMARY <one line> SOURCES <files> [LIBS <libraries>])
# adds the command `vfd <name>`: its module libvfd_cmd_<name>.so, built from
# module_main.cpp, SOURCES (cmd_<name>.cpp registers the command with the same
# name, summary and order) and vfd_cli + LIBS, and its line in `vfd --help`
# (ORDER sorts the list). Building `vfd` builds every command's module.
# module_main.cpp is compiled once (it parses CLI11: ~10 s) and linked into every module.
add_library(vfd_module_main OBJECT module_main.cpp)
target_link_libraries(vfd_module_main PRIVATE vfd_cli)
vfd_warnings(vfd_module_main)
set_property(GLOBAL PROPERTY VFD_COMMAND_TABLE "")
function(vfd_command name)
  cmake_parse_arguments(PARSE_ARGV 1 C "" "ORDER;SUMMARY" "SOURCES;LIBS")
  vfd_module(vfd_cmd_${name} $<TARGET_OBJECTS:vfd_module_main> ${C_SOURCES})
  target_link_libraries(vfd_cmd_${name} PRIVATE vfd_cli ${C_LIBS})
  add_dependencies(vfd vfd_cmd_${name})
  set_property(GLOBAL APPEND_STRING PROPERTY VFD_COMMAND_TABLE
               "    {\"${name}\", \"${C_SUMMARY}\", ${C_ORDER}},\n")
endfunction()

vfd_command(design ORDER 10
  SUMMARY "Build, edit and analyse a designed field; write its report"
  SOURCES cmd_design.cpp)

set(demo_sources cmd_demo.cpp demo_design.cpp)
set(demo_libs "")
# vfd paint (painterly rendering, issue 6).
if(TARGET vfd_painterly)
  add_library(vfd_paint_run STATIC paint_run.cpp)
  target_link_libraries(vfd_paint_run PUBLIC vfd_cli vfd_painterly)
  vfd_warnings(vfd_paint_run)
  vfd_command(paint ORDER 20
    SUMMARY "Paint a photo with brush strokes along the designed field (Hertzmann 1998)"
    SOURCES cmd_paint.cpp LIBS vfd_paint_run)
  list(APPEND demo_sources paint_demo.cpp)
  list(APPEND demo_libs vfd_paint_run)
endif()

# vfd hatch (pencil hatching, issue 12).
if(TARGET vfd_hatching)
  add_library(vfd_hatch_run STATIC hatch_run.cpp)
  target_link_libraries(vfd_hatch_run PUBLIC vfd_cli vfd_hatching)
  vfd_warnings(vfd_hatch_run)
  vfd_command(hatch ORDER 30
    SUMMARY "Hatch a mesh in pencil, ink or charcoal along the designed field (IBFV)"
    SOURCES cmd_hatch.cpp LIBS vfd_hatch_run)
  list(APPEND demo_sources hatch_demo.cpp)
  list(APPEND demo_libs vfd_hatch_run)
endif()

# vfd texsynth (texture synthesis oriented by the field, issue 13).
if(TARGET vfd_texsynth)
  vfd_command(texsynth ORDER 30
    SUMMARY "Synthesise a texture oriented by the designed field (Wei-Levoy, Turk 2001)"
    SOURCES cmd_texsynth.cpp LIBS vfd_texsynth)
  list(APPEND demo_sources texsynth_demo.cpp)
  list(APPEND demo_libs vfd_texsynth)
endif()

# vfd studio (the interactive window, issue 15): the only module that links
# GLFW and OpenGL.
if(TARGET vfd_studio_gl)
  vfd_command(studio ORDER 50
    SUMMARY "Design fields interactively: live flow, topology and edits (window)"
    SOURCES cmd_studio.cpp LIBS vfd_studio_gl)
endif()

vfd_command(demo ORDER 90
  SUMMARY "Run the main job on the bundled samples and write a gallery"
  SOURCES ${demo_sources} LIBS ${demo_libs})
# Default root of the bundled samples for `vfd demo` (override with --samples).
target_compile_definitions(vfd_cmd_demo PRIVATE VFD_SAMPLES_ROOT="${CMAKE_SOURCE_DIR}")

get_property(table GLOBAL PROPERTY VFD_COMMAND_TABLE)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/vfd_commands.inc CONTENT "${table}")
