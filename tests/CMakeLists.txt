include(GoogleTest)

# Folder of the team's shared test data (meshes, photos, exemplars). Tests that
# need it skip with a message when it is absent (a fresh machine has none).
set(VFD_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "vfdesign shared test data")

function(vfd_test_executable name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VFD_SHARED_DATA="${VFD_SHARED_DATA}"
    VFD_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VFD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  vfd_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

vfd_test_executable(vfd_core_tests
  core/test_geodesics.cpp
  core/test_mesh.cpp
  core/test_polar_map.cpp
  core/test_vector_field.cpp
)
target_link_libraries(vfd_core_tests PRIVATE vfd_core)
