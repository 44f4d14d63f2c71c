cmake_minimum_required(VERSION 3.22)
project(vfdesign VERSION 0.1.0 LANGUAGES CXX)

option(VFD_BUILD_TESTS  "Build the GoogleTest suites" ON)
option(VFD_BUILD_BENCH  "Build the Google Benchmark programs" OFF)
option(VFD_BUILD_STUDIO "Build the interactive studio (GLFW, Dear ImGui, OpenGL)" ON)
option(VFD_BUILD_FUZZ   "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
# clang links a sanitizer's runtime into the executable only, so a module built with it has
# undefined sanitizer symbols until it is loaded: scripts/sanitize.sh and scripts/fuzz.sh turn
# this off for their clang builds.
option(VFD_MODULE_NO_UNDEFINED "Link modules with --no-undefined" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(VFD_CCACHE ccache)
if(VFD_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VFD_CCACHE})
endif()

# Every object may end up in a shared module (the `vfd` subcommands and the
# OpenImageIO plugin are dlopen'ed), so all code is position independent;
# without semantic interposition it optimises as well as position-dependent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
# A binary records only the shared libraries it calls: Debian's linker would
# otherwise record every library on its command line, and each costs start-up.
add_link_options(LINKER:--as-needed)

# Unity builds (CMake's UNITY_BUILD): each target's sources compiled in batches of sixteen, one
# compiler run per batch. Most of a source's compile here is parsing and code generation of the
# same Eigen, GoogleTest, nlohmann-json and standard-library code (measured: six test sources
# took 68 s of CPU one by one and 35 s as one batch; a precompiled header saved only 2%; two
# batches of 8 merged into one of 16 took 20% less CPU for core's tests, 11% less for core). On by
# default only without ccache, as on a fresh machine or CI: while iterating, ccache's hits and
# rebuilding one source instead of its batch save more. The landing build turns it on, so every
# source must compile beside the others of its target (no clashing names at namespace scope,
# even in unnamed namespaces).
if(VFD_CCACHE)
  set(vfd_unity_default OFF)
else()
  set(vfd_unity_default ON)
endif()
option(VFD_UNITY "Compile each target's sources in batches (unity build)" ${vfd_unity_default})
set(CMAKE_UNITY_BUILD ${VFD_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

# Per-target warnings: every project target calls vfd_warnings(<target>).
function(vfd_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                         -Wno-deprecated-enum-enum-conversion
                         # GCC 12 reports false -Wrestrict positives inside std::string.
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# vfd_module(<name> sources...): a plugin library loaded at run time with
# vfd::moduleSymbol() (vfd/core/utilities/module_loader.hpp), built into
# ${VFD_MODULE_DIR}. The static libraries it links stay private to it.
set(VFD_MODULE_DIR ${CMAKE_BINARY_DIR}/modules)
function(vfd_module name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VFD_MODULE_DIR})
  target_link_options(${name} PRIVATE LINKER:--exclude-libs,ALL)
  if(VFD_MODULE_NO_UNDEFINED)
    target_link_options(${name} PRIVATE LINKER:--no-undefined)
  endif()
  vfd_warnings(${name})
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)

# Everything beyond the core is optional at configure time so that the core
# builds and tests with only Eigen and nlohmann-json installed.
find_package(OpenImageIO QUIET)
find_package(OpenCV QUIET COMPONENTS core imgproc)
find_package(CLI11 QUIET)
find_package(PNG QUIET)
find_package(JPEG QUIET)
if(OpenImageIO_FOUND AND OpenCV_FOUND AND PNG_FOUND AND JPEG_FOUND)
  set(VFD_HAVE_IMAGES ON)
  foreach(module images render painterly hatching texsynth studio)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
      add_subdirectory(${module})
    endif()
  endforeach()
  if(CLI11_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
    add_subdirectory(app)
  else()
    message(WARNING "CLI11 not found: the vfd command is not built (apt-get install libcli11-dev)")
  endif()
else()
  message(WARNING "OpenImageIO, OpenCV, libpng or libjpeg not found: only vfd_core is built")
endif()

if(VFD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(VFD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(VFD_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
