#!/bin/sh
# The batch commands never load a window library (docs/design.md §2): only the
# studio's module may need GLFW or OpenGL. usage: check_no_gl.sh MODULE_DIR VFD
set -eu
status=0
for f in "$1"/libvfd_cmd_*.so "$2"; do
  case "$f" in *libvfd_cmd_studio.so) continue ;; esac
  if readelf -d "$f" | grep -E 'NEEDED.*(libglfw|libGL|libOpenGL|libGLX|libEGL)'; then
    echo "$f needs a window library" >&2
    status=1
  fi
done
readelf -d "$1/libvfd_cmd_studio.so" | grep -q 'NEEDED.*libglfw' ||
  { echo "libvfd_cmd_studio.so does not link GLFW: the check above checks nothing" >&2; exit 1; }
exit $status
