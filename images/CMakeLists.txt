# vfd_images: the Image type, file I/O, colour encodings, resizing and the
# cv::Mat bridge (OpenCV). Depends on vfd_core for error types, atomic writes
# and module loading only.
#
# PNG and JPEG are read and written here through libpng and libjpeg-turbo.
# TIFF and OpenEXR go through OpenImageIO, in the plugin libvfd_images_oiio.so
# that image_io.cpp loads on the first such file: OpenImageIO's ~250 shared
# libraries cost a program nothing until then.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

add_library(vfd_images
  src/colour.cpp
  src/cv_bridge.cpp
  src/image_io.cpp
  src/jpeg_codec.cpp
  src/png_codec.cpp
  src/resize.cpp
  src/thread_pools.cpp
)
target_include_directories(vfd_images PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vfd_images
  PUBLIC vfd_core opencv_core
  PRIVATE PNG::PNG JPEG::JPEG opencv_imgproc)
vfd_warnings(vfd_images)
# The OpenCV users stay objects of their own in a unity build: batched with
# image_io.cpp they would make every program that reads an image load OpenCV
# (tests/app/check_front_libraries.sh checks `vfd paint`'s module).
set_source_files_properties(src/cv_bridge.cpp src/resize.cpp src/thread_pools.cpp PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON)

# Internal headers for the tests and fuzzers that use the codecs' entry points
# (src/image_io_internal.hpp), included by name: images' one internal folder.
add_library(vfd_images_internal INTERFACE)
target_include_directories(vfd_images_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vfd_images_internal INTERFACE vfd_images)

vfd_module(vfd_images_oiio src/oiio_plugin.cpp)
target_link_libraries(vfd_images_oiio PRIVATE OpenImageIO::OpenImageIO)
# Whatever uses vfd_images gets the plugin built too.
add_dependencies(vfd_images vfd_images_oiio)
