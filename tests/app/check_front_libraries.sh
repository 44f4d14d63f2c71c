#!/bin/sh
# The `vfd` front (main.cpp, front.cpp) links no solver library: CHOLMOD pulls
# in the BLAS, and OpenBLAS starts its thread pool when it is loaded, before
# the front can set OPENBLAS_NUM_THREADS for --threads (issue 16); it would
# also cost every `vfd --version` the load. Only command modules may need
# them. usage: check_front_libraries.sh VFD MODULE_DIR
set -eu
if readelf -d "$1" | grep -E 'NEEDED.*(libcholmod|libblas|libopenblas|liblapack|libgomp|libmetis)'; then
  echo "$1 links a solver library" >&2
  exit 1
fi
readelf -d "$2/libvfd_cmd_design.so" | grep -q 'NEEDED.*libcholmod' ||
  { echo "libvfd_cmd_design.so does not link CHOLMOD: the check above checks nothing" >&2; exit 1; }
