// libFuzzer target: the image reader on PNG and JPEG content (issue 18), in
// memory through images_detail::decodeImage(), which readImage() calls after
// reading the file. Content starting with the PNG signature is decoded as a
// .png, anything else as a .jpg (so both decoders and the format check see
// arbitrary bytes). Limits are readImage()'s defaults.
#include <cstring>

#include "fuzz_input.hpp"
#include "image_io_internal.hpp"

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer names the entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const bool png = size >= 8 && std::memcmp(data, kPng, 8) == 0;
  vfd::fuzz::expectResultOrBadInput(
      [&] { (void)vfd::images_detail::decodeImage(data, size, png ? "fuzz.png" : "fuzz.jpg"); });
  return 0;
}
