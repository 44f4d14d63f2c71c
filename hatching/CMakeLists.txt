# vfd_hatching: pencil hatching of meshes by image-based flow visualisation on
# the designed field (depends on core, images and render).
add_library(vfd_hatching
  src/feature_lines.cpp
  src/hatch_style.cpp
  src/hatching.cpp
  src/ibfv.cpp
  src/paper_grain.cpp
  src/plane_hatching.cpp
  src/tone.cpp
)
target_include_directories(vfd_hatching PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_hatching PUBLIC vfd_core vfd_images vfd_render Threads::Threads)
vfd_warnings(vfd_hatching)
