// Round trips through every format x sample type x channel layout, header-only
// reads, encoding tags, and the atomic, validated writer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "image_io_internal.hpp"
#include "image_test_util.hpp"
#include "test_support.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/thread_limit.hpp"
#include "vfd/images/colour.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd {
namespace {

using test::TempDir;

/// Test image holding values the file type stores exactly.
Image exactImageFor(BitDepth depth, int channels, uint32_t seed) {
  const int w = 23, h = 17;  // odd sizes catch stride mistakes
  switch (depth) {
    case BitDepth::U8:
      return test::quantisedNoise(w, h, channels, 255, seed, Encoding::SRGB);
    case BitDepth::U16:
      return test::quantisedNoise(w, h, channels, 65535, seed, Encoding::SRGB);
    case BitDepth::Half: {
      // k / 2048 in [0, 1] is exact in half; scale some pixels up to test range > 1.
      Image img = test::quantisedNoise(w, h, channels, 2048, seed, Encoding::Linear);
      for (size_t i = 0; i < img.pixels.size(); i += 7) img.pixels[i] *= 4.0f;
      return img;
    }
    default: {
      Image img(w, h, channels, Encoding::Linear);
      test::Xorshift rng(seed);
      for (float& v : img.pixels) v = static_cast<float>(rng.next()) / 4294967296.0f * 6.0f - 1.0f;
      return img;
    }
  }
}

/// Writes and reads back one image per depth and channel layout the format
/// stores losslessly. (One test per format rather than one per case: every
/// test process pays ~1 s to load OpenImageIO's shared libraries.)
void expectExactRoundTrips(const std::string& ext, std::initializer_list<BitDepth> depths) {
  for (BitDepth depth : depths)
    for (int channels = 1; channels <= 4; ++channels) {
      SCOPED_TRACE(ext + " " + toString(depth) + " " + std::to_string(channels) + " channels");
      TempDir dir;
      const auto file = dir / ("img" + ext);
      const Image original = exactImageFor(depth, channels, 1234u + channels);
      WriteOptions opts;
      opts.depth = depth;
      writeImage(file, original, opts);

      const ImageFileSpec spec = readImageSpec(file);
      EXPECT_EQ(spec.width, original.width);
      EXPECT_EQ(spec.height, original.height);
      EXPECT_EQ(spec.channels, channels);
      EXPECT_EQ(spec.depth, depth);
      EXPECT_EQ(spec.encoding, original.encoding);

      const Image back = readImage(file);
      ASSERT_EQ(back.width, original.width);
      ASSERT_EQ(back.height, original.height);
      ASSERT_EQ(back.channels, original.channels);
      EXPECT_EQ(back.encoding, original.encoding);
      ASSERT_EQ(back.pixels.size(), original.pixels.size());
      for (size_t i = 0; i < original.pixels.size(); ++i)
        ASSERT_EQ(back.pixels[i], original.pixels[i]) << "sample " << i;
      EXPECT_EQ(dir.entries(), std::vector<std::string>{"img" + ext});  // no temporary left
    }
}

TEST(ExactRoundTrip, Png8And16Bit) {
  expectExactRoundTrips(".png", {BitDepth::U8, BitDepth::U16});
}
TEST(ExactRoundTrip, Tiff8And16BitAndFloat) {
  expectExactRoundTrips(".tif", {BitDepth::U8, BitDepth::U16, BitDepth::Float});
}
TEST(ExactRoundTrip, ExrHalfAndFloat) {
  expectExactRoundTrips(".exr", {BitDepth::Half, BitDepth::Float});
}

// --threads reaches OpenImageIO's and OpenEXR's own pools (issue 16): under a process thread
// limit of n, OpenImageIO uses n threads and OpenEXR n - 1 workers beside the calling thread
// (-1: no pool); no limit gives back their defaults (OpenImageIO reads "all cores" back as
// the core count). The files keep their exact pixels.
TEST(ExactRoundTrip, ExrUnderAThreadLimit) {
  const std::vector<std::pair<int, std::pair<int, int>>> cases{
      {1, {1, -1}}, {2, {2, 1}}, {3, {3, 2}}};
  for (const auto& [n, expected] : cases) {
    setThreadLimit(n);
    EXPECT_EQ(images_detail::openImageIoThreads(), expected) << "limit " << n;
    if (n == 1) expectExactRoundTrips(".exr", {BitDepth::Half, BitDepth::Float});
  }
  setThreadLimit(0);
  const auto [threads, exr_threads] = images_detail::openImageIoThreads();
  EXPECT_GE(threads, 1);
  EXPECT_EQ(exr_threads, 0);
}

// The PNG writer compresses bands of rows on the process's workers: the file is the same
// bytes under any thread limit (8- and 16-bit, every layout, a height of several bands and of
// one short band), and reads back exactly.
TEST(ImageIoWrite, PngBytesDoNotDependOnTheThreadLimit) {
  const TempDir dir;
  for (const auto& [channels, depth, height] :
       std::vector<std::tuple<int, BitDepth, int>>{{1, BitDepth::U8, 300},
                                                   {2, BitDepth::U16, 130},
                                                   {3, BitDepth::U8, 1100},
                                                   {4, BitDepth::U16, 7}}) {
    const Image img = test::quantisedNoise(97, height, channels,
                                           depth == BitDepth::U8 ? 255 : 65535, 7, Encoding::SRGB);
    WriteOptions o;
    o.depth = depth;
    std::vector<std::string> files;
    for (int n : {1, 2, 3}) {
      setThreadLimit(n);
      const std::filesystem::path p = dir / ("t" + std::to_string(n) + ".png");
      writeImage(p, img, o);
      files.push_back(test::readText(p));
      EXPECT_EQ(readImage(p).pixels, img.pixels) << channels << " channels, limit " << n;
    }
    setThreadLimit(0);
    EXPECT_EQ(files[0], files[1]) << channels << " channels";
    EXPECT_EQ(files[0], files[2]) << channels << " channels";
  }
}

/// Smooth colour image: JPEG's target content.
Image smoothImage(int channels) {
  Image img(64, 48, channels, Encoding::SRGB);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < channels; ++c)
        img.at(x, y, c) = 0.5f + 0.4f * std::sin(0.07f * x + 0.05f * y + 1.3f * c) *
                                     std::cos(0.04f * y - 0.6f * c);
  return img;
}

TEST(JpegRoundTrip, ErrorIsBoundedAndShrinksWithQuality) {
  for (int channels : {1, 3}) {
    SCOPED_TRACE(std::to_string(channels) + " channels");
    TempDir dir;
    const Image original = smoothImage(channels);
    WriteOptions high, low;
    high.jpeg_quality = 95;
    low.jpeg_quality = 30;
    writeImage(dir / "high.jpg", original, high);
    writeImage(dir / "low.jpg", original, low);
    const Image h = readImage(dir / "high.jpg");
    const Image l = readImage(dir / "low.jpg");
    ASSERT_EQ(h.channels, channels);
    ASSERT_EQ(h.width, original.width);
    EXPECT_EQ(h.encoding, Encoding::SRGB);
    double sumHigh = 0, sumLow = 0;
    for (size_t i = 0; i < original.pixels.size(); ++i) {
      sumHigh += std::abs(h.pixels[i] - original.pixels[i]);
      sumLow += std::abs(l.pixels[i] - original.pixels[i]);
    }
    const double meanHigh = sumHigh / original.pixels.size();
    const double meanLow = sumLow / original.pixels.size();
    EXPECT_LT(test::maxAbsDiff(h, original), 0.03f);
    EXPECT_LT(meanHigh, 0.006);
    EXPECT_GT(meanLow, meanHigh);
    EXPECT_LT(std::filesystem::file_size(dir / "low.jpg"),
              std::filesystem::file_size(dir / "high.jpg"));
    EXPECT_EQ(readImageSpec(dir / "high.jpg").depth, BitDepth::U8);
  }
}

TEST(ImageIo, AutoDepthIs8BitForPngAndHalfForExr) {
  TempDir dir;
  const Image img = test::quantisedNoise(8, 8, 3, 255, 5, Encoding::SRGB);
  writeImage(dir / "a.png", img);
  writeImage(dir / "a.tif", img);
  writeImage(dir / "a.exr", toLinear(img));
  EXPECT_EQ(readImageSpec(dir / "a.png").depth, BitDepth::U8);
  EXPECT_EQ(readImageSpec(dir / "a.tif").depth, BitDepth::U8);
  EXPECT_EQ(readImageSpec(dir / "a.exr").depth, BitDepth::Half);
  EXPECT_EQ(readImageSpec(dir / "a.exr").format, "openexr");
}

TEST(ImageIo, WriterConvertsToTheEncodingItStores) {
  TempDir dir;
  // An sRGB image written as float EXR is stored linear (EXR's convention)...
  const Image srgb = test::quantisedNoise(9, 7, 4, 255, 11, Encoding::SRGB);
  WriteOptions asFloat;
  asFloat.depth = BitDepth::Float;
  writeImage(dir / "lin.exr", srgb, asFloat);
  const Image lin = readImage(dir / "lin.exr");
  EXPECT_EQ(lin.encoding, Encoding::Linear);
  for (size_t p = 0; p < srgb.pixels.size() / 4; ++p) {
    for (int c = 0; c < 3; ++c)
      ASSERT_FLOAT_EQ(lin.pixels[p * 4 + c], srgbToLinear(srgb.pixels[p * 4 + c]));
    ASSERT_EQ(lin.pixels[p * 4 + 3], srgb.pixels[p * 4 + 3]) << "alpha must not be converted";
  }
  // ...and ReadOptions brings it back to sRGB within float rounding.
  ReadOptions toSrgbOpts;
  toSrgbOpts.encoding = Encoding::SRGB;
  const Image again = readImage(dir / "lin.exr", toSrgbOpts);
  EXPECT_EQ(again.encoding, Encoding::SRGB);
  EXPECT_LT(test::maxAbsDiff(again, srgb), 1e-6f);
}

TEST(ImageIo, PngRecordsALinearEncodingOthersRefuse) {
  TempDir dir;
  const Image lin = test::quantisedNoise(10, 6, 1, 65535, 3, Encoding::Linear);
  WriteOptions o;
  o.depth = BitDepth::U16;
  o.encoding = Encoding::Linear;  // keep linear samples in a 16-bit file
  writeImage(dir / "lin.png", lin, o);
  const Image back = readImage(dir / "lin.png");
  EXPECT_EQ(back.encoding, Encoding::Linear);
  EXPECT_EQ(back.pixels, lin.pixels);
  EXPECT_EQ(readImageSpec(dir / "lin.png").encoding, Encoding::Linear);
  // TIFF, JPEG and EXR have no tag we can rely on: refuse rather than lose it.
  EXPECT_THROW(writeImage(dir / "lin.tif", lin, o), InvalidInputError);
  WriteOptions j;
  j.encoding = Encoding::Linear;
  EXPECT_THROW(writeImage(dir / "lin.jpg", lin, j), InvalidInputError);
  WriteOptions e;
  e.encoding = Encoding::SRGB;
  EXPECT_THROW(writeImage(dir / "srgb.exr", lin, e), InvalidInputError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"lin.png"});
}

TEST(ImageIo, ReadOptionsConvertChannels) {
  TempDir dir;
  Image rgba = test::quantisedNoise(5, 4, 4, 255, 8, Encoding::SRGB);
  writeImage(dir / "rgba.png", rgba);
  ReadOptions grey;
  grey.channels = 1;
  const Image g = readImage(dir / "rgba.png", grey);
  ASSERT_EQ(g.channels, 1);
  EXPECT_EQ(g.pixels, withChannels(readImage(dir / "rgba.png"), 1).pixels);
  ReadOptions bad;
  bad.channels = 5;
  EXPECT_THROW(readImage(dir / "rgba.png", bad), InvalidInputError);
}

TEST(ImageIo, StraightAlphaIsKeptWhereAlphaIsZero) {
  // PNG and TIFF store unassociated alpha; colour under alpha 0 must survive
  // (no premultiplication on the way in or out).
  TempDir dir;
  Image img(2, 1, 4, Encoding::SRGB);
  img.pixels = {0.2f, 0.4f, 0.6f, 0.0f, 1.0f, 0.0f, 0.0f, 128.0f / 255.0f};
  for (int k = 0; k < 3; ++k) img.pixels[k] = std::round(img.pixels[k] * 255.0f) / 255.0f;
  for (const char* name : {"a.png", "a.tif"}) {
    writeImage(dir / name, img);
    EXPECT_EQ(readImage(dir / name).pixels, img.pixels) << name;
  }
}

TEST(ImageIo, ExtensionIsCaseInsensitiveAndOverwriteReplaces) {
  TempDir dir;
  const auto file = dir / "UPPER.PNG";
  writeImage(file, test::quantisedNoise(4, 4, 3, 255, 1, Encoding::SRGB));
  const Image second = test::quantisedNoise(6, 2, 1, 255, 2, Encoding::SRGB);
  writeImage(file, second);
  const Image back = readImage(file);
  EXPECT_EQ(back.width, 6);
  EXPECT_EQ(back.pixels, second.pixels);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"UPPER.PNG"});
}

TEST(ImageIo, QuantisationRoundsAndClamps) {
  TempDir dir;
  Image img(5, 1, 1, Encoding::SRGB);
  img.pixels = {-0.5f, 0.4f / 255.0f, 0.6f / 255.0f, 1.7f, std::nanf("")};
  writeImage(dir / "q.png", img);
  const Image back = readImage(dir / "q.png");
  EXPECT_EQ(back.pixels, (std::vector<float>{0.0f, 0.0f, 1.0f / 255.0f, 1.0f, 0.0f}));
}

// Rows long enough for the writer's 16-sample blocks and a tail: every
// sample is lround(255 v) of v clamped to [0, 1], NaN 0, whichever part of
// the row it is in.
TEST(ImageIo, QuantisationOfLongRowsRoundsAndClamps) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> v = {std::nanf(""), -0.0f,       -inf, inf,  -1e-30f, 1e-30f,
                          1.0f,          0.99999994f, 2.0f, 0.5f, -0.5f};
  for (int k = 0; k < 255; k += 9) v.push_back((k + 0.5f) / 255.0f);  // halves round up
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);
  while (v.size() < 3 * 47) v.push_back(u(rng));
  TempDir dir;
  Image img(47, 1, 3, Encoding::SRGB);
  img.pixels = v;
  writeImage(dir / "q.png", img);
  const Image back = readImage(dir / "q.png");
  ASSERT_EQ(back.pixels.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const float c = v[i] > 0.0f ? std::min(v[i], 1.0f) : 0.0f;
    const long q = std::lround(c * 255.0f);
    EXPECT_EQ(back.pixels[i], static_cast<float>(q) / 255.0f) << i << ": " << v[i];
  }
}

// ---- writer validation and atomicity --------------------------------------

void expectNoFiles(const TempDir& dir) {
  EXPECT_TRUE(dir.entries().empty());
}

template <typename E>
void expectWriteError(const std::filesystem::path& file, const Image& img, const WriteOptions& o,
                      const std::string& fragment) {
  try {
    writeImage(file, img, o);
    ADD_FAILURE() << "no exception writing " << file;
  } catch (const E& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

TEST(ImageIoWrite, RejectsWhatTheFormatCannotStore) {
  TempDir dir;
  const Image rgb = test::quantisedNoise(4, 4, 3, 255, 1, Encoding::SRGB);
  const Image rgba = test::quantisedNoise(4, 4, 4, 255, 1, Encoding::SRGB);
  WriteOptions o;
  o.depth = BitDepth::Float;
  expectWriteError<InvalidInputError>(dir / "f.png", rgb, o, "PNG cannot store float");
  o.depth = BitDepth::U16;
  expectWriteError<InvalidInputError>(dir / "f.jpg", rgb, o, "JPEG cannot store 16-bit");
  o.depth = BitDepth::U8;
  expectWriteError<InvalidInputError>(dir / "f.exr", rgb, o, "OpenEXR cannot store 8-bit");
  o.depth = BitDepth::Half;
  expectWriteError<InvalidInputError>(dir / "f.tif", rgb, o, "TIFF cannot store half");
  expectWriteError<InvalidInputError>(dir / "a.jpg", rgba, {}, "alpha");
  WriteOptions q;
  q.jpeg_quality = 0;
  expectWriteError<InvalidInputError>(dir / "q.jpg", rgb, q, "quality 0");
  expectWriteError<InvalidInputError>(dir / "e.png", Image(), {}, "empty image");
  Image broken = rgb;
  broken.pixels.pop_back();
  expectWriteError<InvalidInputError>(dir / "b.png", broken, {}, "expected 48");
  Image five(2, 2, 5);
  expectWriteError<InvalidInputError>(dir / "c.png", five, {}, "5 channels");
  expectWriteError<IoError>(dir / "x.bmp", rgb, {}, "unsupported image format \".bmp\"");
  expectNoFiles(dir);
}

TEST(ImageIoWrite, MissingFolderFailsCleanlyAndLeavesNothing) {
  TempDir dir;
  const auto file = dir / "no" / "such" / "folder.png";
  expectWriteError<IoError>(file, test::quantisedNoise(4, 4, 3, 255, 1, Encoding::SRGB), {},
                            "does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  expectNoFiles(dir);
}

TEST(ImageIoWrite, FailedWriteLeavesExistingFileUntouched) {
  TempDir dir;
  const auto file = dir / "keep.jpg";
  const Image grey = test::quantisedNoise(8, 8, 1, 255, 4, Encoding::SRGB);
  writeImage(file, grey);
  const auto before = std::filesystem::file_size(file);
  expectWriteError<InvalidInputError>(file, test::quantisedNoise(8, 8, 2, 255, 4, Encoding::SRGB),
                                      {}, "alpha");
  EXPECT_EQ(std::filesystem::file_size(file), before);
  EXPECT_EQ(readImage(file).channels, 1);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.jpg"});
}

TEST(ImageIoWrite, TargetThatIsAFolderFailsAndLeavesNoTemporary) {
  TempDir dir;
  std::filesystem::create_directory(dir / "taken.png");
  expectWriteError<IoError>(
      dir / "taken.png", test::quantisedNoise(4, 4, 3, 255, 1, Encoding::SRGB), {}, "cannot write");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.png"});
}

// ---- real photos -----------------------------------------------------------

TEST(ImageIo, ReadsTheSharedPhotos) {
  VFD_REQUIRE_SHARED_DATA();
  const auto cat = test::sharedData() / "photos" / "cat_chelsea.png";
  const ImageFileSpec spec = readImageSpec(cat);
  EXPECT_EQ(spec.width, 451);
  EXPECT_EQ(spec.height, 300);
  EXPECT_EQ(spec.channels, 3);
  const Image img = readImage(cat);
  ASSERT_EQ(img.pixels.size(), 451u * 300u * 3u);
  double mean = 0;
  for (float v : img.pixels) mean += v;
  mean /= img.pixels.size();
  EXPECT_GT(mean, 0.2);  // a real photo, neither black nor white
  EXPECT_LT(mean, 0.8);
  const Image fruits = readImage(test::sharedData() / "photos" / "fruits.jpg");
  EXPECT_EQ(fruits.width, 512);
  EXPECT_EQ(fruits.height, 480);
}

}  // namespace
}  // namespace vfd
