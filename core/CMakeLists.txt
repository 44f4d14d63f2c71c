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
  src/geodesic_fmm.cpp
  src/geodesic_heat.cpp
  src/matrix_actions.cpp
  src/large_array.cpp
  src/mesh.cpp
  src/movement.cpp
  src/polar_extension.cpp
  src/mesh_io.cpp
  src/mesh_io_obj.cpp
  src/mesh_io_off.cpp
  src/mesh_io_ply.cpp
  src/poincare_index.cpp
  src/polar_map.cpp
  src/process_memory.cpp
  src/region.cpp
  src/region_growing.cpp
  src/report_io.cpp
  src/sample_grid.cpp
  src/separatrices.cpp
  src/singularities.cpp
  src/smoothing.cpp
  src/multifrontal_cholesky.cpp
  src/sparse_cholesky.cpp
  src/subdivision.cpp
  src/surface_basis.cpp
  src/surface_singularity.cpp
  src/topology.cpp
  src/transport.cpp
  src/vector_field.cpp
  src/vector_heat.cpp
)
target_include_directories(vfd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
vfd_warnings(vfd_core)

# CHOLMOD (SuiteSparse) factors and solves the heat-method systems several
# times faster than Eigen's SimplicialLDLT; without it vfd_core falls back to
# Eigen so that it still builds with Eigen alone.
find_path(VFD_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(VFD_CHOLMOD_LIBRARY cholmod)
if(VFD_CHOLMOD_INCLUDE_DIR AND VFD_CHOLMOD_LIBRARY)
  message(STATUS "CHOLMOD: ${VFD_CHOLMOD_LIBRARY}")
  target_include_directories(vfd_core PRIVATE ${VFD_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(vfd_core PRIVATE ${VFD_CHOLMOD_LIBRARY})
  target_compile_definitions(vfd_core PRIVATE VFD_HAVE_CHOLMOD)
else()
  message(STATUS "CHOLMOD not found: heat-method solves use Eigen (apt-get install libsuitesparse-dev)")
endif()
