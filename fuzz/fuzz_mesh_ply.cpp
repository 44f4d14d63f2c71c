// libFuzzer target: loadMesh() on a .ply file holding the input (issue 18).
#include "fuzz_input.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer names the entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static vfd::fuzz::ScratchFile file(".ply");
  const auto& path = file.write(data, size);
  vfd::fuzz::expectResultOrBadInput([&] { (void)vfd::loadMesh(path); });
  return 0;
}
