# vfd_render: CPU pictures of fields and meshes (depends on core and images).
add_library(vfd_render
  src/field_picture.cpp
  src/mesh_picture.cpp
  src/display_field.cpp
  src/rasterizer.cpp
  src/region_outline.cpp
  src/vertex_color_picture.cpp
)
target_include_directories(vfd_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_render PUBLIC vfd_core)
if(TARGET vfd_images)
  target_link_libraries(vfd_render PUBLIC vfd_images)
else()
  # Until the images module builds a library, its Image type is header-only.
  target_include_directories(vfd_render PUBLIC ${CMAKE_SOURCE_DIR}/images/include)
endif()
vfd_warnings(vfd_render)
