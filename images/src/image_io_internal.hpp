#pragma once
// Entry points of image_io.cpp for the fuzzers and the tests. Internal to
// vfd_images.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "codec.hpp"
#include "vfd/images/image.hpp"

namespace vfd::images_detail {

/// Decodes PNG or JPEG content held in memory exactly as readImage() decodes
/// a file named `name` holding it (the name gives the messages and the
/// expected format), within `limits`. Throws IoError or InvalidInputError as
/// readImage() does; other content is an InvalidInputError.
Image decodeImage(const std::uint8_t* data, std::size_t size, const std::filesystem::path& name,
                  const codec::DecodeLimits& limits = {});

/// Reads any file OpenImageIO reads (PNG and JPEG included) through the
/// OpenImageIO plugin, as readImage() read every file before the built-in
/// codecs: the reference the built-in PNG and JPEG decoders are compared to.
Image readWithOpenImageIO(const std::filesystem::path& path);

}  // namespace vfd::images_detail
