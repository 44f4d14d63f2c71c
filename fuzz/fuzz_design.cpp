// libFuzzer target: the design-document parser and validator (issue 18),
// parseDesign() on the input as JSON text.
#include <string>

#include "fuzz_input.hpp"
#include "vfd/core/document/design_io.hpp"

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer names the entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vfd::fuzz::expectResultOrBadInput([&] { (void)vfd::parseDesign(text, "/nonexistent"); });
  return 0;
}
