# vfd_core: Eigen and nlohmann-json only (no OpenCV, OIIO or GL).
add_library(vfd_core
  src/analysis.cpp
  src/atomic_file.cpp
  src/cancellation.cpp
  src/conley.cpp
  src/design.cpp
  src/design_field.cpp
  src/design_io.cpp
  src/editing_internal.cpp
  src/edits.cpp
  src/elements.cpp
  src/face_quantities.cpp
  src/field_grid.cpp
  src/generators.cpp
  src/matrix_actions.cpp
  src/mesh.cpp
  src/movement.cpp
  src/mesh_io.cpp
  src/mesh_io_obj.cpp
  src/mesh_io_off.cpp
  src/mesh_io_ply.cpp
  src/poincare_index.cpp
  src/region.cpp
  src/region_growing.cpp
  src/report_io.cpp
  src/sample_grid.cpp
  src/separatrices.cpp
  src/singularities.cpp
  src/smoothing.cpp
  src/subdivision.cpp
  src/surface_singularity.cpp
  src/topology.cpp
  src/vector_field.cpp
)
target_include_directories(vfd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
vfd_warnings(vfd_core)
