# libFuzzer targets for the readers (issue 18): OBJ, PLY and OFF meshes, PNG/JPEG images, the
# design document. Built only with -DVFD_BUILD_FUZZ=ON and clang; scripts/fuzz.sh configures such
# a build (ASan + UBSan and -fsanitize=fuzzer-no-link; only the readers below are compiled) and
# runs each target for a bounded time from its seed corpus (fuzz/corpus/<target>, plus the
# bad-input corpus).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VFD_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
endif()

function(vfd_fuzzer name source)
  add_executable(${name} ${source})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  vfd_warnings(${name})
endfunction()

# The targets link only what the readers need: the sources below, compiled again in this folder,
# not the whole of vfd_core and vfd_images (the fuzz build then compiles a small part of the
# tree: CI time, issue 18). A reader that starts to call into another source fails to link here;
# add that source to the list.
set(vfd_core_src ${PROJECT_SOURCE_DIR}/core/src)
set(vfd_images_src ${PROJECT_SOURCE_DIR}/images/src)
add_library(vfd_fuzz_readers STATIC
  ${vfd_core_src}/mesh/io/mesh_io.cpp
  ${vfd_core_src}/mesh/io/read_obj.cpp
  ${vfd_core_src}/mesh/io/read_off.cpp
  ${vfd_core_src}/mesh/io/read_ply.cpp
  ${vfd_core_src}/mesh/io/repair.cpp
  ${vfd_core_src}/mesh/mesh.cpp
  ${vfd_core_src}/document/design.cpp
  ${vfd_core_src}/document/design_io.cpp
  ${vfd_core_src}/field/elements.cpp
  ${vfd_core_src}/utilities/rotation.cpp
  ${vfd_core_src}/utilities/atomic_file.cpp
  ${vfd_core_src}/utilities/large_array.cpp
  ${vfd_core_src}/utilities/repeated_sum.cpp
  ${vfd_core_src}/utilities/thread_limit.cpp
)
target_include_directories(vfd_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/core/include ${vfd_core_src})
target_link_libraries(vfd_fuzz_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                              Threads::Threads ${CMAKE_DL_LIBS})
vfd_warnings(vfd_fuzz_readers)

vfd_fuzzer(vfd_fuzz_mesh_obj fuzz_mesh_obj.cpp vfd_fuzz_readers)
vfd_fuzzer(vfd_fuzz_mesh_ply fuzz_mesh_ply.cpp vfd_fuzz_readers)
vfd_fuzzer(vfd_fuzz_mesh_off fuzz_mesh_off.cpp vfd_fuzz_readers)
vfd_fuzzer(vfd_fuzz_design fuzz_design.cpp vfd_fuzz_readers)
if(VFD_MODULE_NO_UNDEFINED)
  message(FATAL_ERROR "VFD_BUILD_FUZZ needs -DVFD_MODULE_NO_UNDEFINED=OFF: the sanitizer runtime is in the executables")
endif()
if(TARGET vfd_images)
  add_library(vfd_fuzz_image_reader STATIC
    ${vfd_images_src}/image_io.cpp
    ${vfd_images_src}/jpeg_codec.cpp
    ${vfd_images_src}/png_codec.cpp
    ${vfd_images_src}/colour.cpp
    ${vfd_core_src}/utilities/module_loader.cpp
  )
  target_include_directories(vfd_fuzz_image_reader PUBLIC ${PROJECT_SOURCE_DIR}/images/include
                                                          ${vfd_images_src})
  target_link_libraries(vfd_fuzz_image_reader PUBLIC vfd_fuzz_readers opencv_core PNG::PNG JPEG::JPEG)
  vfd_warnings(vfd_fuzz_image_reader)
  vfd_fuzzer(vfd_fuzz_image fuzz_image.cpp vfd_fuzz_image_reader)
endif()
