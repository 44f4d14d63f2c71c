# vfd_images: the Image type, file I/O through OpenImageIO, colour encodings,
# resizing and the cv::Mat bridge (OpenCV). Depends on vfd_core for error types
# and atomic writes only.
add_library(vfd_images
  src/colour.cpp
  src/cv_bridge.cpp
  src/image_io.cpp
  src/resize.cpp
)
target_include_directories(vfd_images PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_images
  PUBLIC vfd_core opencv_core
  PRIVATE OpenImageIO::OpenImageIO opencv_imgproc)
vfd_warnings(vfd_images)
