// libFuzzer target: the image reader on PNG and JPEG content (issue 18), in
// memory through images_detail::decodeImage(), which readImage() calls after
// reading the file. Content starting with the PNG signature is decoded as a
// .png, anything else as a .jpg (so both decoders and the format check see
// arbitrary bytes). The size limit is 16M samples instead of readImage()'s
// 2^30: a JPEG can hold a huge image in a few bytes (arithmetic coding, or a
// scan that ends early and is filled in), and 2^30 float samples is 4 GB, past
// the fuzzer's 2 GB allocation limit; what the limit protects is tested in the
// bad-input corpus (tests/data/bad/images).
#include <cstring>

#include "fuzz_input.hpp"
#include "image_io_internal.hpp"

// NOLINTNEXTLINE(readability-identifier-naming): libFuzzer names the entry point
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const bool png = size >= 8 && std::memcmp(data, kPng, 8) == 0;
  vfd::codec::DecodeLimits limits;
  limits.max_samples = std::size_t(1) << 24;
  vfd::fuzz::expectResultOrBadInput([&] {
    (void)vfd::images_detail::decodeImage(data, size, png ? "fuzz.png" : "fuzz.jpg", limits);
  });
  return 0;
}
