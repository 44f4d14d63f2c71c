# Google Benchmark programs (-DVFD_BUILD_BENCH=ON); never part of ctest.
# Run e.g. `build/bench/vfd_bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true`.
function(vfd_benchmark name)
  add_executable(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/bench_process.cpp)
  target_link_libraries(${name} PRIVATE vfd_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VFD_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
                                             VFD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vfd_warnings(${name})
endfunction()

# Each module adds its benchmark executable below, e.g.
#   vfd_benchmark(vfd_bench_core bench_mesh_io.cpp bench_planar.cpp)
#   target_link_libraries(vfd_bench_core PRIVATE vfd_core)

vfd_benchmark(vfd_bench_core bench_mesh_io.cpp)
target_link_libraries(vfd_bench_core PRIVATE vfd_core)

# Planar design and analysis (issue 3).
vfd_benchmark(vfd_bench_planar bench_planar.cpp)
target_link_libraries(vfd_bench_planar PRIVATE vfd_core)
if(TARGET vfd_render)
  target_sources(vfd_bench_planar PRIVATE bench_picture.cpp)
  target_link_libraries(vfd_bench_planar PRIVATE vfd_render)
endif()

# Editing (issue 4; on the 150.8K-vertex bunny, issue 16).
vfd_benchmark(vfd_bench_editing bench_editing.cpp bench_mesh_edits.cpp)
target_link_libraries(vfd_bench_editing PRIVATE vfd_core)
target_link_libraries(vfd_bench_editing PRIVATE vfd_core_internal)  # numerical/multifrontal_cholesky.hpp
# CHOLMOD's supernodal factorisation beside ours (core/CMakeLists.txt finds it).
if(VFD_CHOLMOD_INCLUDE_DIR AND VFD_CHOLMOD_LIBRARY)
  target_include_directories(vfd_bench_editing SYSTEM PRIVATE ${VFD_CHOLMOD_INCLUDE_DIR})
  target_link_libraries(vfd_bench_editing PRIVATE ${VFD_CHOLMOD_LIBRARY})
  target_compile_definitions(vfd_bench_editing PRIVATE VFD_HAVE_CHOLMOD)
endif()

# Painterly rendering (issue 6).
if(TARGET vfd_painterly)
  vfd_benchmark(vfd_bench_painterly bench_painterly.cpp)
  target_link_libraries(vfd_bench_painterly PRIVATE vfd_painterly ${OpenCV_LIBS})
  target_include_directories(vfd_bench_painterly SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  # Issue 17: inputs and picture comparison for bench/paint_side_by_side.sh.
  add_executable(vfd_paint_bench_tool paint_bench_tool.cpp)
  target_link_libraries(vfd_paint_bench_tool PRIVATE vfd_images ${OpenCV_LIBS})
  target_include_directories(vfd_paint_bench_tool SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(vfd_paint_bench_tool PRIVATE VFD_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
  vfd_warnings(vfd_paint_bench_tool)
endif()

# Hatching (issue 12): IBFV steps, the scalar warp-and-blend peer, the still.
if(TARGET vfd_hatching)
  vfd_benchmark(vfd_bench_hatching bench_hatching.cpp)
  target_link_libraries(vfd_bench_hatching PRIVATE vfd_hatching)
endif()

# Image I/O, sRGB conversion and resizing (issue 2, images).
if(TARGET vfd_images)
  vfd_benchmark(vfd_bench_images bench_images.cpp)
  target_link_libraries(vfd_bench_images PRIVATE vfd_images)
endif()

# Surface fields: geodesics, polar maps, basis fields, analysis (issue 5).
vfd_benchmark(vfd_bench_surface bench_surface.cpp)
target_link_libraries(vfd_bench_surface PRIVATE vfd_core)

# Whole-process `vfd` runs: start-up, --help, paint at 1280x850 (issue 18).
if(TARGET vfd AND TARGET vfd_images)
  vfd_benchmark(vfd_bench_cli bench_cli.cpp)
  target_link_libraries(vfd_bench_cli PRIVATE vfd_images nlohmann_json::nlohmann_json)
  add_executable(vfd_bench_spawn spawn_rss.cpp)
  vfd_warnings(vfd_bench_spawn)
  target_compile_definitions(vfd_bench_cli PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>"
                                                   VFD_BENCH_SPAWN="$<TARGET_FILE:vfd_bench_spawn>")
  add_dependencies(vfd_bench_cli vfd vfd_bench_spawn)
endif()

# Texture synthesis (issue 13): planar 512 x 512 from 128 x 128, in and whole process.
if(TARGET vfd_texsynth AND TARGET vfd)
  vfd_benchmark(vfd_bench_texsynth bench_texsynth.cpp)
  target_link_libraries(vfd_bench_texsynth PRIVATE vfd_texsynth)
  target_compile_definitions(vfd_bench_texsynth PRIVATE VFD_CLI_PATH="$<TARGET_FILE:vfd>")
  add_dependencies(vfd_bench_texsynth vfd)
endif()

# The studio's drag latency (issue 15); bench/studio_fps.sh measures its frame rate.
if(TARGET vfd_studio)
  vfd_benchmark(vfd_bench_studio bench_studio.cpp)
  target_link_libraries(vfd_bench_studio PRIVATE vfd_studio)
endif()

# bench/run (issue 16) on one quick row: the script, its build-tree checks and its table parser
# work. It asserts no speed (speed goals are the table's business, not the suite's).
if(VFD_BUILD_TESTS)
  add_test(NAME bench_run_smoke
           COMMAND sh -c "bash \"$1/bench/run\" \"$2\" --quick --no-build --no-process --filter PlaneGrid > \"$2/bench-run-smoke.txt\" && grep -q '^| issue | figure | goal | median | min | max |' \"$2/bench-run-smoke.txt\" && grep -qE '^[|] #16 [|] plane 1025.: the grid mesh alone [|] < 20 ms [|] [0-9.,]+ ms [|]' \"$2/bench-run-smoke.txt\""
                   _ ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_run_smoke PROPERTIES LABELS bench)
endif()
