# vfd_core: Eigen and nlohmann-json only (no OpenCV, OIIO or GL).
#
# Folders, one concept each, in dependency order: a file may include headers of
# its own folder and of the folders listed before it, never of a folder listed
# after it (tests/core/test_include_direction.cpp reads this list and checks
# every #include under core/). Public headers are include/vfd/core/<folder>/,
# sources and internal headers src/<folder>/ (internal ones are included as
# "<folder>/<name>.hpp", src being a private include folder).
#
# include-direction:
#   utilities   errors, vector types, rotations, threads, progress, atomic files, large arrays,
#               loading vfd's plugin modules
#   numerical   sparse Cholesky factorisations (internal)
#   mesh        the triangle mesh, generators, subdivision, corner transport, gradients
#   mesh/io     reading OBJ/PLY/OFF with repairs, writing PLY
#   geodesics   fast marching, heat method, vector heat method, geodesic polar maps
#   field       vector fields, design elements, surface basis fields, face quantities, grids
#   analysis    field topology: Poincare indices, singularities, separatrices
#   editing     face regions, region growing, Conley index, matrix actions, smoothing,
#               pair cancellation, singularity movement
#   document    the design document and the report (their JSON), a document's field and edits
# end include-direction
add_library(vfd_core
  src/analysis/analysis.cpp
  src/analysis/field_topology.cpp
  src/analysis/poincare_index.cpp
  src/analysis/polyline_simplification.cpp
  src/analysis/separatrices.cpp
  src/analysis/singularities.cpp
  src/analysis/surface_singularity.cpp
  src/document/design.cpp
  src/document/design_field.cpp
  src/document/design_field_cache.cpp
  src/document/design_io.cpp
  src/document/edits.cpp
  src/document/report.cpp
  src/document/report_io.cpp
  src/document/singularity_roles.cpp
  src/editing/cancellation.cpp
  src/editing/conley.cpp
  src/editing/matrix_actions.cpp
  src/editing/movement.cpp
  src/editing/polar_extension.cpp
  src/editing/region.cpp
  src/editing/region_growing.cpp
  src/editing/smoothing.cpp
  src/editing/topological_editing.cpp
  src/field/elements.cpp
  src/field/face_quantities.cpp
  src/field/field_grid.cpp
  src/field/sample_grid.cpp
  src/field/smoothest_field.cpp
  src/field/surface_basis.cpp
  src/field/trivial_connection.cpp
  src/field/vector_field.cpp
  src/geodesics/geodesic_fmm.cpp
  src/geodesics/geodesic_heat.cpp
  src/geodesics/laplacian_pattern.cpp
  src/geodesics/polar_map.cpp
  src/geodesics/vector_heat.cpp
  src/mesh/corner_transport.cpp
  src/mesh/generators.cpp
  src/mesh/gradients.cpp
  src/mesh/io/mesh_io.cpp
  src/mesh/io/read_obj.cpp
  src/mesh/io/read_off.cpp
  src/mesh/io/read_ply.cpp
  src/mesh/io/repair.cpp
  src/mesh/mesh.cpp
  src/mesh/subdivision.cpp
  src/numerical/multifrontal_cholesky.cpp
  src/numerical/sparse_cholesky.cpp
  src/utilities/atomic_file.cpp
  src/utilities/large_array.cpp
  src/utilities/module_loader.cpp
  src/utilities/process_memory.cpp
  src/utilities/repeated_sum.cpp
  src/utilities/rotation.cpp
  src/utilities/thread_limit.cpp
)
target_include_directories(vfd_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                               ${CMAKE_DL_LIBS})
set_source_files_properties(src/utilities/module_loader.cpp PROPERTIES
                            COMPILE_DEFINITIONS VFD_MODULE_DIR="${VFD_MODULE_DIR}")
# The `vfd` front links process_memory.cpp and module_loader.cpp alone: in a
# unity batch with the solvers it would load CHOLMOD and OpenBLAS at start-up,
# whose pool starts before the front can set OPENBLAS_NUM_THREADS.
set_source_files_properties(src/utilities/process_memory.cpp PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON)
vfd_warnings(vfd_core)

# The one internal include folder outside core: tests and benchmarks that test
# internal pieces (solvers, editing helpers) link vfd_core_internal and include
# them as "<folder>/<name>.hpp". Nothing else may use it.
add_library(vfd_core_internal INTERFACE)
target_include_directories(vfd_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_core_internal INTERFACE vfd_core)

# CHOLMOD (SuiteSparse) factors and solves the heat-method systems several
# times faster than Eigen's SimplicialLDLT; without it vfd_core falls back to
# Eigen so that it still builds with Eigen alone. CHOLMOD is called through the
# plugin libvfd_core_cholmod.so (src/numerical/cholmod_plugin.hpp), loaded on
# the first factorisation: its BLAS, LAPACK, METIS and OpenMP cost a program
# nothing until then.
find_path(VFD_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(VFD_CHOLMOD_LIBRARY cholmod)
# SuiteSparse_config: the plugin sets CHOLMOD's allocator there.
find_library(VFD_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(VFD_CHOLMOD_INCLUDE_DIR AND VFD_CHOLMOD_LIBRARY AND VFD_SUITESPARSECONFIG_LIBRARY)
  message(STATUS "CHOLMOD: ${VFD_CHOLMOD_LIBRARY}")
  target_compile_definitions(vfd_core PRIVATE VFD_HAVE_CHOLMOD)
  vfd_module(vfd_core_cholmod src/numerical/cholmod_plugin.cpp)
  target_include_directories(vfd_core_cholmod PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_include_directories(vfd_core_cholmod SYSTEM PRIVATE ${VFD_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(vfd_core_cholmod PRIVATE ${VFD_CHOLMOD_LIBRARY}
                                                 ${VFD_SUITESPARSECONFIG_LIBRARY})
  # Whatever uses vfd_core gets the plugin built too.
  add_dependencies(vfd_core vfd_core_cholmod)
else()
  message(STATUS "CHOLMOD not found: heat-method solves use Eigen (apt-get install libsuitesparse-dev)")
endif()
