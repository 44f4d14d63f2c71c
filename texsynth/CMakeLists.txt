# vfd_texsynth: texture synthesis oriented by the designed field (issue 13):
# the planar mode (pixel synthesis over a Gaussian pyramid, each neighbourhood
# read in the field's frame) and the surface mode (a subdivision hierarchy of
# points, neighbourhoods laid out in each tangent plane along the field).
add_library(vfd_texsynth
  src/candidate_distances.cpp
  src/exemplar_pyramid.cpp
  src/neighbourhood_index.cpp
  src/planar_synthesis.cpp
  src/stripe_exemplar.cpp
  src/surface_hierarchy.cpp
  src/surface_synthesis.cpp
  src/synthesis_options.cpp
  src/tangent_walk.cpp
  src/texture_scale.cpp
)
target_include_directories(vfd_texsynth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_texsynth PUBLIC vfd_core vfd_images vfd_render)
vfd_warnings(vfd_texsynth)
