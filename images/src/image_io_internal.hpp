#pragma once
// Entry points of image_io.cpp for the fuzzers and the tests. Internal to
// vfd_images.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <utility>

#include "codec.hpp"
#include "vfd/images/image.hpp"

namespace vfd::images_detail {

/// Decodes PNG or JPEG content held in memory exactly as readImage() decodes
/// a file named `name` holding it (the name gives the messages and the
/// expected format), within `limits`. Throws IoError or InvalidInputError as
/// readImage() does; other content is an InvalidInputError.
Image decodeImage(const std::uint8_t* data, std::size_t size, const std::filesystem::path& name,
                  const codec::DecodeLimits& limits = {});

/// How many float samples readImage() reserves before the first row of a JPEG
/// of `totalSamples` held in `fileBytes` bytes: the whole image, unless the
/// file is too small to be likely to hold it. A JPEG names its size in its
/// header and libjpeg only finds a truncated or empty scan while decoding, so
/// a few hundred bytes claiming 14300 x 14300 pixels must not cost 2.4 GB
/// before the first row fails; such a file's buffer grows as its rows arrive
/// instead. 256 samples per byte is beyond any photograph (typically 10-40)
/// and beyond baseline Huffman coding of flat content. (A PNG's size is
/// checked against what zlib can expand before anything is reserved.)
std::size_t initialReserve(std::size_t totalSamples, std::size_t fileBytes);

/// Reads any file OpenImageIO reads (PNG and JPEG included) through the
/// OpenImageIO plugin, as readImage() read every file before the built-in
/// codecs: the reference the built-in PNG and JPEG decoders are compared to.
Image readWithOpenImageIO(const std::filesystem::path& path);

/// OpenImageIO's thread attributes ("threads", "exr_threads") after the plugin applied the
/// process's thread limit, as the next TIFF or EXR file would use them (loads the plugin).
std::pair<int, int> openImageIoThreads();

}  // namespace vfd::images_detail
