#!/bin/sh
# The `vfd` front (main.cpp, front.cpp) links no solver library: CHOLMOD pulls
# in the BLAS, and OpenBLAS starts its thread pool when it is loaded, before
# the front can set OPENBLAS_NUM_THREADS for --threads (issue 16); it would
# also cost every `vfd --version` the load. Only command modules and plugins
# may need them. usage: check_front_libraries.sh VFD MODULE_DIR
set -eu
if readelf -d "$1" | grep -E 'NEEDED.*(libcholmod|libblas|libopenblas|liblapack|libgomp|libmetis)'; then
  echo "$1 links a solver library" >&2
  exit 1
fi
# Nor does `vfd paint`'s module (issue 17: its start-up): CHOLMOD is the plugin
# libvfd_core_cholmod.so, OpenCV that of the paper's filters.
if readelf -d "$2/libvfd_cmd_paint.so" |
    grep -E 'NEEDED.*(libcholmod|libblas|libopenblas|liblapack|libgomp|libmetis|libopencv)'; then
  echo "libvfd_cmd_paint.so links a solver or OpenCV library" >&2
  exit 1
fi
readelf -d "$2/libvfd_core_cholmod.so" | grep -q 'NEEDED.*libcholmod' ||
  { echo "libvfd_core_cholmod.so does not link CHOLMOD: the checks above check nothing" >&2; exit 1; }
readelf -d "$2/libvfd_painterly_cv.so" | grep -q 'NEEDED.*libopencv' ||
  { echo "libvfd_painterly_cv.so does not link OpenCV: the check above checks nothing" >&2; exit 1; }
