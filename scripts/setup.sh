#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root), builds in Release, then either
# runs the demo on the bundled samples (`demo`) or the whole test suite (`test`).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-demo}"

# ninja-build: the build's generator (scripts/lib/generator.sh says why).
# libopenblas-dev: the BLAS of CHOLMOD's supernodal factorisation, which bench_editing
# compares with the multifrontal Cholesky of region smoothing.
# openimageio-tools: Debian 12's OpenImageIO CMake package (libopenimageio-dev)
# lists its command-line tools (iconvert, oiiotool, ...) as imported targets and
# find_package(OpenImageIO) fails when they are absent, yet libopenimageio-dev
# does not depend on the package that ships them.
# libopengl-dev: libOpenGL.so, CMake's OpenGL::OpenGL (the studio links it); libgl-dev
# and libglfw3-dev do not bring it, and a clean root lacks it.
packages=(build-essential cmake pkg-config libeigen3-dev nlohmann-json3-dev libcli11-dev
          libopencv-dev libopenimageio-dev openimageio-tools libpng-dev libjpeg-dev
          libgtest-dev libgmock-dev libbenchmark-dev libglfw3-dev libimgui-dev libgl-dev
          libopengl-dev xvfb xauth python3 python3-jsonschema libsuitesparse-dev clang-format clang-tidy
          libopenblas-dev libstb-dev fonts-dejavu-core ninja-build)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build="${VFD_BUILD_DIR:-build}"
source scripts/lib/generator.sh
vfd_generator "$build"
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DVFD_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j"$(nproc)"

case "$mode" in
  demo) "$build/app/vfd" demo -o demo-out ;;
  test)
    # The studio's tests need a display: run the suite under a virtual one.
    if command -v xvfb-run >/dev/null; then
      xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
    else
      ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
    fi ;;
  *) echo "usage: scripts/setup.sh demo|test" >&2; exit 2 ;;
esac
