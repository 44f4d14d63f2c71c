# vfd_painterly: Hertzmann 1998 layered painting steered by a designed field.
# Its parallel loops run on its own workers (src/worker_pool.hpp); OpenCV
# (core, imgproc) computes the paper's Gaussian blur and Sobel gradient in the
# plugin libvfd_painterly_cv.so, loaded only when a layer uses them
# (src/paper_filters.hpp), so the author's reference loads no OpenCV.
add_library(vfd_painterly
  src/author/author_blur.cpp
  src/author/java_color.cpp
  src/author/stamp_brush.cpp
  src/author/stamp_key_lanes.cpp
  src/author/zbuffer_compositor.cpp
  src/blend_weight.cpp
  src/paint.cpp
  src/painting_json.cpp
  src/paper_filters.cpp
  src/photo_design.cpp
  src/raster.cpp
  src/reference.cpp
  src/sequence_compositor.cpp
  src/stroke_height.cpp
  src/stroke_tracing.cpp
  src/style.cpp
  src/worker_pool.cpp
)
target_include_directories(vfd_painterly PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_painterly PUBLIC vfd_core vfd_images)
vfd_warnings(vfd_painterly)

vfd_module(vfd_painterly_cv src/paper_filters_plugin.cpp)
target_link_libraries(vfd_painterly_cv PRIVATE opencv_core opencv_imgproc)
target_include_directories(vfd_painterly_cv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Whatever uses vfd_painterly gets the plugin built too.
add_dependencies(vfd_painterly vfd_painterly_cv)
# The author reference reproduces his double-precision arithmetic bit for bit:
# no fused multiply-adds.
target_compile_options(vfd_painterly PRIVATE -ffp-contract=off)

# Internal headers for the tests that test them (raster.hpp), included by name:
# painterly/src is painterly's one internal include folder.
add_library(vfd_painterly_internal INTERFACE)
target_include_directories(vfd_painterly_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_painterly_internal INTERFACE vfd_painterly)
