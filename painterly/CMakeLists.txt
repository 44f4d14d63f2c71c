# vfd_painterly: Hertzmann 1998 layered painting steered by a designed field.
# OpenCV (core, imgproc) is used inside only: blur, Sobel, parallel_for_.
add_library(vfd_painterly
  src/author/author_blur.cpp
  src/author/java_color.cpp
  src/author/stamp_brush.cpp
  src/author/zbuffer_compositor.cpp
  src/blend_weight.cpp
  src/paint.cpp
  src/painting_json.cpp
  src/photo_design.cpp
  src/raster.cpp
  src/reference.cpp
  src/sequence_compositor.cpp
  src/stroke_height.cpp
  src/stroke_tracing.cpp
  src/style.cpp
)
target_include_directories(vfd_painterly PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_painterly PUBLIC vfd_core vfd_images PRIVATE ${OpenCV_LIBS})
target_include_directories(vfd_painterly SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
vfd_warnings(vfd_painterly)
# The author reference reproduces his double-precision arithmetic bit for bit:
# no fused multiply-adds.
target_compile_options(vfd_painterly PRIVATE -ffp-contract=off)

# Internal headers for the tests that test them (raster.hpp), included by name:
# painterly/src is painterly's one internal include folder.
add_library(vfd_painterly_internal INTERFACE)
target_include_directories(vfd_painterly_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_painterly_internal INTERFACE vfd_painterly)
