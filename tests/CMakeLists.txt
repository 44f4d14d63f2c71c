include(GoogleTest)

# Folder of the team's shared test data (meshes, photos, exemplars). Tests that
# need it skip with a message when it is absent (a fresh machine has none).
set(VFD_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "vfdesign shared test data")

# Compile options of the test drivers alone (tests/), after the build's own flags. A Release
# build compiles them at -O1: their code is GoogleTest's assertions and small checks, -O1
# compiles a batch of them in 16 % less CPU than -O3 (GCC 12, core's first test batch) and the
# code under test keeps the build's flags. scripts/sanitize.sh sets its own value (CI time,
# issue 18).
set(VFD_TEST_DRIVER_OPTIONS "$<$<CONFIG:Release>:-O1>" CACHE STRING
    "Compile options of the test drivers (not of the code they test)")

# vfd_test_executable(<name> sources... [PROPERTIES <CTest properties of every test>])
function(vfd_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "PROPERTIES")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VFD_SHARED_DATA="${VFD_SHARED_DATA}"
    VFD_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VFD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  vfd_warnings(${name})
  target_compile_options(${name} PRIVATE ${VFD_TEST_DRIVER_OPTIONS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${arg_PROPERTIES})
endfunction()

# Core tests mirror core's folders (tests/core/<folder>/test_*.cpp); shared
# fixtures are tests/core/*.hpp, included as "core/<name>.hpp".
vfd_test_executable(vfd_core_tests
  core/analysis/test_polyline_simplification.cpp
  core/analysis/test_separatrices.cpp
  core/analysis/test_singularities.cpp
  core/analysis/test_surface_analysis.cpp
  core/analysis/test_vertex_singularity.cpp
  core/document/test_design_field.cpp
  core/document/test_design_field_cache.cpp
  core/document/test_design_io.cpp
  core/document/test_edits.cpp
  core/document/test_planar_smoothest.cpp
  core/document/test_report_io.cpp
  core/document/test_singularity_roles.cpp
  core/editing/test_cancellation.cpp
  core/editing/test_edit_checks.cpp
  core/editing/test_matrix_actions.cpp
  core/editing/test_movement.cpp
  core/editing/test_movement_conley.cpp
  core/editing/test_polar_extension.cpp
  core/editing/test_region.cpp
  core/editing/test_region_growing.cpp
  core/editing/test_region_sets.cpp
  core/editing/test_smoothing.cpp
  core/editing/test_surface_movement.cpp
  core/field/test_elements.cpp
  core/field/test_far_field.cpp
  core/field/test_sample_grid.cpp
  core/field/test_extras_by_cause.cpp
  core/field/test_smoothest_field.cpp
  core/field/test_surface_field.cpp
  core/field/test_trivial_connection.cpp
  core/field/test_vector_field.cpp
  core/geodesics/test_geodesics.cpp
  core/geodesics/test_laplacian_pattern.cpp
  core/geodesics/test_polar_map.cpp
  core/mesh/io/test_mesh_io.cpp
  core/mesh/test_generators.cpp
  core/mesh/test_mesh.cpp
  core/mesh/test_subdivision.cpp
  core/numerical/test_multifrontal_cholesky.cpp
  core/numerical/test_sparse_cholesky.cpp
  core/test_design_citations.cpp
  core/test_include_direction.cpp
  core/utilities/test_large_array.cpp
  core/utilities/test_parallel.cpp
  core/utilities/test_repeated_sum.cpp
  core/utilities/test_thread_limit.cpp
)
# Internal headers (solvers, editing helpers) through the one documented
# internal include folder, core/src (vfd_core_internal).
target_link_libraries(vfd_core_tests PRIVATE vfd_core vfd_core_internal)

if(TARGET vfd_images)
  vfd_test_executable(vfd_images_tests
    images/test_bad_images.cpp
    images/test_codec_parity.cpp
    images/test_colour.cpp
    images/test_cv_bridge.cpp
    images/test_image_io.cpp
    images/test_resize.cpp
    images/test_samples.cpp
  )
  # PNG/JPEG: the codec parity test writes its variants with libpng/libjpeg.
  target_link_libraries(vfd_images_tests PRIVATE vfd_images vfd_images_internal opencv_imgproc
                                                 PNG::PNG JPEG::JPEG)
  # Cross-checks against OpenCV's own codecs (part of libopencv-dev), in their own
  # executable: libopencv_imgcodecs loads 140 shared libraries, which every test process of
  # vfd_images_tests paid at start-up for these two tests (0.29 s of CPU per process under
  # the sanitizers, 54 processes; issue 18, CI time).
  if(TARGET opencv_imgcodecs)
    vfd_test_executable(vfd_images_interop_tests images/test_interop.cpp)
    target_link_libraries(vfd_images_interop_tests PRIVATE vfd_images vfd_images_internal
                                                           opencv_imgproc opencv_imgcodecs)
  endif()
endif()

# CLI tests: run the built `vfd` binary (only when it is built).
if(TARGET vfd)
  vfd_test_executable(vfd_cli_tests
    app/cli_runner.cpp
    app/test_cli.cpp
    app/test_cli_surface_move.cpp
    app/test_cli_threads.cpp
  )
  # Links no image libraries: each test process starts fast.
  target_compile_definitions(vfd_cli_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
  target_link_libraries(vfd_cli_tests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(vfd_cli_tests vfd)
  add_test(NAME vfd_front_needs_no_solver
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/check_front_libraries.sh $<TARGET_FILE:vfd>
                   ${VFD_MODULE_DIR})

  # `vfd demo` once for the suite (test_demo_gallery.cpp says why): its gallery is the fixture
  # vfd_demo_gallery, which vfd_schema_validation reads.
  set(VFD_DEMO_GALLERY ${CMAKE_CURRENT_BINARY_DIR}/demo_gallery)
  vfd_test_executable(vfd_demo_tests
    app/cli_runner.cpp
    app/test_demo_gallery.cpp
    PROPERTIES FIXTURES_SETUP vfd_demo_gallery
  )
  target_compile_definitions(vfd_demo_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>"
                                                    VFD_DEMO_GALLERY="${VFD_DEMO_GALLERY}")
  target_link_libraries(vfd_demo_tests PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(vfd_demo_tests vfd)

  # The CLI's shared code (vfd_cli), in process.
  vfd_test_executable(vfd_cli_unit_tests
    app/cli_runner.cpp
    app/test_cli_common.cpp
    app/test_design_run.cpp
  )
  target_compile_definitions(vfd_cli_unit_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
  target_link_libraries(vfd_cli_unit_tests PRIVATE vfd_cli vfd_images)

  # Every report the CLI writes, and every design document in the repository,
  # checked against the JSON Schemas in docs/schema (python3-jsonschema).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME vfd_schema_validation
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/validate_schemas.py
                     --vfd $<TARGET_FILE:vfd> --source ${CMAKE_SOURCE_DIR}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/schema_validation
                     --demo ${VFD_DEMO_GALLERY})
    set_tests_properties(vfd_schema_validation PROPERTIES TIMEOUT 300
                         FIXTURES_REQUIRED vfd_demo_gallery)
    # README.md documents every command and flag `vfd --help` names (issue 18).
    add_test(NAME vfd_readme_documents_every_command
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/check_readme.py
                     --vfd $<TARGET_FILE:vfd> --readme ${CMAKE_SOURCE_DIR}/README.md)
  endif()
endif()

if(TARGET vfd_render)
  vfd_test_executable(vfd_render_tests
    render/test_display_field.cpp
    render/test_field_picture.cpp
    render/test_rasterizer.cpp
  )
  target_link_libraries(vfd_render_tests PRIVATE vfd_render)
endif()

if(TARGET vfd_hatching)
  vfd_test_executable(vfd_hatching_tests
    hatching/test_hatch_cancel.cpp
    hatching/test_hatching.cpp
    hatching/test_ibfv.cpp
    hatching/test_plane_hatching.cpp
  )
  target_link_libraries(vfd_hatching_tests PRIVATE vfd_hatching)
  # `vfd hatch` end to end, when the CLI is built.
  if(TARGET vfd)
    target_sources(vfd_hatching_tests PRIVATE hatching/test_cmd_hatch.cpp app/cli_runner.cpp)
    target_compile_definitions(vfd_hatching_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
    add_dependencies(vfd_hatching_tests vfd)
  endif()
endif()

if(TARGET vfd_painterly)
  vfd_test_executable(vfd_painterly_tests
    painterly/test_paint.cpp
    painterly/test_paint_cancel.cpp
    painterly/test_raster.cpp
    painterly/test_reference.cpp
    painterly/test_style.cpp
    painterly/test_texture.cpp
  )
  target_link_libraries(vfd_painterly_tests PRIVATE vfd_painterly vfd_painterly_internal ${OpenCV_LIBS})
  target_include_directories(vfd_painterly_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  # `vfd paint` end to end, when the CLI is built.
  if(TARGET vfd)
    target_sources(vfd_painterly_tests PRIVATE painterly/test_cmd_paint.cpp app/cli_runner.cpp)
    target_compile_definitions(vfd_painterly_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
    target_link_libraries(vfd_painterly_tests PRIVATE nlohmann_json::nlohmann_json)
    add_dependencies(vfd_painterly_tests vfd)
  endif()
endif()

# Texture synthesis (issue 13).
if(TARGET vfd_texsynth)
  vfd_test_executable(vfd_texsynth_tests
    texsynth/test_candidate_distances.cpp
    texsynth/test_planar_synthesis.cpp
    texsynth/test_surface_synthesis.cpp
    texsynth/test_synthesis_cancel.cpp
    texsynth/test_texture_scale.cpp
  )
  target_link_libraries(vfd_texsynth_tests PRIVATE vfd_texsynth)
  # The searches' batched distances (texsynth/src/candidate_distances.hpp) are tested directly.
  target_include_directories(vfd_texsynth_tests PRIVATE ${CMAKE_SOURCE_DIR}/texsynth/src)
  if(TARGET vfd)
    target_sources(vfd_texsynth_tests PRIVATE texsynth/test_cmd_texsynth.cpp
      texsynth/test_cmd_texsynth_surface.cpp app/cli_runner.cpp)
    target_compile_definitions(vfd_texsynth_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
    target_link_libraries(vfd_texsynth_tests PRIVATE nlohmann_json::nlohmann_json)
    add_dependencies(vfd_texsynth_tests vfd)
  endif()
endif()

# The studio (issue 15): the headless model, and `vfd studio` under a display.
if(TARGET vfd_studio)
  vfd_test_executable(vfd_studio_tests
    app/cli_runner.cpp
    studio/test_action.cpp
    studio/test_history.cpp
    studio/test_mesh_tools.cpp
    studio/test_orbit_view.cpp
    studio/test_preview_jobs.cpp
    studio/test_recent_files.cpp
    studio/test_session.cpp
    studio/test_tools.cpp
  )
  target_link_libraries(vfd_studio_tests PRIVATE vfd_studio)
  # The previews are compared with the commands' outputs (test_preview_jobs).
  target_compile_definitions(vfd_studio_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
  add_dependencies(vfd_studio_tests vfd)
endif()
if(TARGET vfd_cmd_studio)
  vfd_test_executable(vfd_studio_cli_tests
    app/cli_runner.cpp
    studio/test_studio_cli.cpp
  )
  target_compile_definitions(vfd_studio_cli_tests PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
  target_link_libraries(vfd_studio_cli_tests PRIVATE vfd_images vfd_render)
  add_dependencies(vfd_studio_cli_tests vfd)
  add_test(NAME vfd_batch_commands_need_no_gl
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/studio/check_no_gl.sh ${VFD_MODULE_DIR}
                   $<TARGET_FILE:vfd>)
endif()
