# Sourced by the build scripts: vfd_generator DIR sets the array `generator` to the CMake
# generator arguments for build folder DIR. A new folder gets Ninja where it is installed
# (setup.sh installs it): Make orders a target's compiles after the targets it links, so on two
# cores a one-batch target (painterly, each command module) often compiles alone, while Ninja
# starts every compile whose inputs exist (issue 18, CI time). A folder already configured keeps
# its generator (CMake refuses to switch one).
vfd_generator() {
  generator=()
  [ -f "$1/CMakeCache.txt" ] && return 0
  command -v ninja > /dev/null && generator=(-G Ninja)
  return 0
}
