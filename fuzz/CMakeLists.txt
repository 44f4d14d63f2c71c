# libFuzzer targets for the readers (issue 18): OBJ, PLY and OFF meshes, PNG/JPEG images, the
# design document. Built only with -DVFD_BUILD_FUZZ=ON and clang; scripts/fuzz.sh configures such
# a build (the whole tree with ASan + UBSan and -fsanitize=fuzzer-no-link) and runs each target
# for a bounded time from its seed corpus (fuzz/corpus/<target>, plus the bad-input corpus).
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

vfd_fuzzer(vfd_fuzz_mesh_obj fuzz_mesh_obj.cpp vfd_core)
vfd_fuzzer(vfd_fuzz_mesh_ply fuzz_mesh_ply.cpp vfd_core)
vfd_fuzzer(vfd_fuzz_mesh_off fuzz_mesh_off.cpp vfd_core)
vfd_fuzzer(vfd_fuzz_design fuzz_design.cpp vfd_core)
if(VFD_MODULE_NO_UNDEFINED)
  message(FATAL_ERROR "VFD_BUILD_FUZZ needs -DVFD_MODULE_NO_UNDEFINED=OFF: the sanitizer runtime is in the executables")
endif()
if(TARGET vfd_images_internal)
  vfd_fuzzer(vfd_fuzz_image fuzz_image.cpp vfd_images_internal)
endif()
