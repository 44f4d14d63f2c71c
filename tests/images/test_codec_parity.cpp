// The built-in PNG and JPEG decoders give exactly the samples, layout and
// encoding OpenImageIO gives (what readImage() returned before it had them):
// on the bundled samples, the bad-image corpus's readable files, and files
// written here with libpng/libjpeg directly in every layout the formats allow
// (palettes, low bit depths, transparency keys, interlacing, gamma tags,
// progressive and restart-marker JPEGs, CMYK and YCCK).
#include <gtest/gtest.h>
#include <png.h>

// jpeglib.h needs size_t and FILE declared first.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <csetjmp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "image_io_internal.hpp"
#include "image_test_util.hpp"
#include "test_support.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd {
namespace {

namespace fs = std::filesystem;

void expectSameAsOpenImageIO(const fs::path& file) {
  SCOPED_TRACE(file.string());
  const Image ours = readImage(file);
  const Image reference = images_detail::readWithOpenImageIO(file);
  ASSERT_EQ(ours.width, reference.width);
  ASSERT_EQ(ours.height, reference.height);
  ASSERT_EQ(ours.channels, reference.channels);
  EXPECT_EQ(ours.encoding, reference.encoding);
  ASSERT_EQ(ours.pixels.size(), reference.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < ours.pixels.size(); ++i)
    differing += ours.pixels[i] != reference.pixels[i];
  EXPECT_EQ(differing, 0u) << "samples differ from OpenImageIO's";
}

// ---- PNG files written with libpng directly --------------------------------

struct PngLayout {
  std::string name;
  int color_type;  // PNG_COLOR_TYPE_*
  int bit_depth;
  bool interlaced = false;
  bool transparency_key = false;  // tRNS chunk
  double gamma = 0;               // gAMA chunk when > 0
  bool srgb = false;              // sRGB chunk
};

int channelsOf(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE:
      return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return 2;
    case PNG_COLOR_TYPE_RGB:
      return 3;
    default:
      return 4;
  }
}

void writePng(const fs::path& file, const PngLayout& l, int width, int height) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, out);
  png_set_IHDR(png, info, width, height, l.bit_depth, l.color_type,
               l.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const int levels = 1 << l.bit_depth;
  if (l.color_type == PNG_COLOR_TYPE_PALETTE) {
    std::vector<png_color> palette(levels);
    std::vector<png_byte> alpha(levels);
    for (int i = 0; i < levels; ++i) {
      palette[i] = {static_cast<png_byte>(i * 37), static_cast<png_byte>(255 - i * 11),
                    static_cast<png_byte>(i * 101)};
      alpha[i] = static_cast<png_byte>(i * 53);
    }
    png_set_PLTE(png, info, palette.data(), levels);
    if (l.transparency_key) png_set_tRNS(png, info, alpha.data(), levels / 2, nullptr);
  } else if (l.transparency_key) {
    png_color_16 key{};
    key.gray = static_cast<png_uint_16>(levels / 3);
    key.red = 7;
    key.green = 9;
    key.blue = 11;
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  if (l.gamma > 0) png_set_gAMA(png, info, l.gamma);
  if (l.srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  if (l.bit_depth < 8) png_set_packing(png);
  if (l.bit_depth == 16) png_set_swap(png);
  const int channels = channelsOf(l.color_type);
  const int bytes = l.bit_depth == 16 ? 2 : 1;
  std::vector<png_byte> image(static_cast<size_t>(width) * height * channels * bytes);
  test::Xorshift rng(static_cast<uint32_t>(l.color_type * 131 + l.bit_depth));
  for (size_t i = 0; i < image.size(); i += bytes) {
    const uint32_t v = rng.below(l.bit_depth == 16 ? 65536 : (l.bit_depth < 8 ? levels : 256));
    // A few samples hit the transparency key exactly.
    const uint32_t sample = (i / bytes) % 7 == 0 && l.transparency_key ? levels / 3 : v;
    if (bytes == 2) {
      image[i] = static_cast<png_byte>(sample & 0xff);
      image[i + 1] = static_cast<png_byte>(sample >> 8);
    } else {
      image[i] = static_cast<png_byte>(sample % (l.bit_depth < 8 ? levels : 256));
    }
  }
  std::vector<png_bytep> rows(height);
  for (int y = 0; y < height; ++y)
    rows[y] = image.data() + static_cast<size_t>(y) * width * channels * bytes;
  png_write_image(png, rows.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(out);
}

TEST(CodecParity, PngInEveryLayoutDecodesAsOpenImageIODecodesIt) {
  const std::vector<PngLayout> layouts = {
      {"grey1", PNG_COLOR_TYPE_GRAY, 1},
      {"grey2", PNG_COLOR_TYPE_GRAY, 2},
      {"grey4_key", PNG_COLOR_TYPE_GRAY, 4, false, true},
      {"grey8", PNG_COLOR_TYPE_GRAY, 8},
      {"grey8_key", PNG_COLOR_TYPE_GRAY, 8, false, true},
      {"grey16_linear", PNG_COLOR_TYPE_GRAY, 16, false, false, 1.0},
      {"grey_alpha8", PNG_COLOR_TYPE_GRAY_ALPHA, 8},
      {"grey_alpha16", PNG_COLOR_TYPE_GRAY_ALPHA, 16},
      {"palette1", PNG_COLOR_TYPE_PALETTE, 1},
      {"palette4_alpha", PNG_COLOR_TYPE_PALETTE, 4, false, true},
      {"palette8", PNG_COLOR_TYPE_PALETTE, 8},
      {"palette8_alpha_interlaced", PNG_COLOR_TYPE_PALETTE, 8, true, true},
      {"rgb8_srgb", PNG_COLOR_TYPE_RGB, 8, false, false, 0, true},
      {"rgb8_key", PNG_COLOR_TYPE_RGB, 8, false, true},
      {"rgb8_gamma22", PNG_COLOR_TYPE_RGB, 8, false, false, 1 / 2.2},
      {"rgb8_interlaced", PNG_COLOR_TYPE_RGB, 8, true},
      {"rgb16_key", PNG_COLOR_TYPE_RGB, 16, false, true},
      {"rgba8", PNG_COLOR_TYPE_RGB_ALPHA, 8},
      {"rgba16_interlaced_linear", PNG_COLOR_TYPE_RGB_ALPHA, 16, true, false, 1.0},
  };
  test::TempDir dir;
  for (const PngLayout& layout : layouts) {
    const fs::path file = dir / (layout.name + ".png");
    writePng(file, layout, 37, 23);  // odd sizes: partial bytes, all Adam7 passes
    expectSameAsOpenImageIO(file);
  }
}

// ---- JPEG files written with libjpeg directly ------------------------------

struct JpegLayout {
  std::string name;
  int components;        // 1 grey, 3 RGB, 4 CMYK
  J_COLOR_SPACE stored;  // colour space in the file
  bool progressive = false;
  int restart_rows = 0;
  int h_sampling = 2, v_sampling = 2;  // luma sampling factors
  bool arithmetic = false;             // arithmetic coding instead of Huffman
  bool flat = false;                   // every sample 128 instead of a pattern
};

void writeJpeg(const fs::path& file, const JpegLayout& l, int width, int height) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  std::FILE* out = std::fopen(file.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  jpeg_stdio_dest(&c, out);
  c.image_width = width;
  c.image_height = height;
  c.input_components = l.components;
  c.in_color_space = l.components == 1 ? JCS_GRAYSCALE : l.components == 3 ? JCS_RGB : JCS_CMYK;
  jpeg_set_defaults(&c);
  jpeg_set_colorspace(&c, l.stored);
  jpeg_set_quality(&c, 80, TRUE);
  if (l.components >= 3) {
    c.comp_info[0].h_samp_factor = l.h_sampling;
    c.comp_info[0].v_samp_factor = l.v_sampling;
  }
  if (l.progressive) jpeg_simple_progression(&c);
  c.arith_code = l.arithmetic ? TRUE : FALSE;
  c.restart_in_rows = l.restart_rows;
  jpeg_start_compress(&c, TRUE);
  std::vector<JSAMPLE> row(static_cast<size_t>(width) * l.components);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < l.components; ++k)
        row[x * l.components + k] =
            l.flat ? JSAMPLE(128)
                   : static_cast<JSAMPLE>((x * (3 + k) + y * (5 - k) + ((x ^ y) & 15) * 9) & 0xff);
    JSAMPROW r = row.data();
    jpeg_write_scanlines(&c, &r, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::fclose(out);
}

TEST(CodecParity, JpegInEveryLayoutDecodesAsOpenImageIODecodesIt) {
  const std::vector<JpegLayout> layouts = {
      {"grey", 1, JCS_GRAYSCALE},
      {"grey_progressive", 1, JCS_GRAYSCALE, true},
      {"ycc420", 3, JCS_YCbCr},
      {"ycc444_restarts", 3, JCS_YCbCr, false, 1, 1, 1},
      {"ycc422_progressive", 3, JCS_YCbCr, true, 0, 2, 1},
      {"rgb_stored", 3, JCS_RGB, false, 0, 1, 1},
      {"cmyk", 4, JCS_CMYK, false, 0, 1, 1},
      {"ycck_progressive", 4, JCS_YCCK, true, 0, 2, 2},
      {"ycc420_arithmetic", 3, JCS_YCbCr, false, 0, 2, 2, true},
  };
  test::TempDir dir;
  for (const JpegLayout& layout : layouts) {
    const fs::path file = dir / (layout.name + ".jpg");
    writeJpeg(file, layout, 45, 29);
    expectSameAsOpenImageIO(file);
  }
}

TEST(CodecParity, BundledSamplesDecodeAsOpenImageIODecodesThem) {
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(test::sourceDir() / "images" / "samples")) {
    if (e.path().filename() == "LICENSES") continue;
    expectSameAsOpenImageIO(e.path());
    ++files;
  }
  EXPECT_GE(files, 8u);
}

TEST(CodecParity, SharedPhotosDecodeAsOpenImageIODecodesThem) {
  VFD_REQUIRE_SHARED_DATA();
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(test::sharedData() / "photos")) {
    expectSameAsOpenImageIO(e.path());
    ++files;
  }
  EXPECT_GE(files, 8u);
}

TEST(CodecParity, DamagedFilesWhoseHeaderReadsFailAsBefore) {
  // The corpus's damaged PNG and JPEG files fail both ways: the built-in
  // decoders do not turn a broken file into a picture.
  for (const char* name :
       {"truncated_data.png", "corrupt_data.png", "corrupt_scan.jpg", "truncated_data.jpg"}) {
    SCOPED_TRACE(name);
    const fs::path file = test::testData() / "bad" / "images" / name;
    EXPECT_THROW(readImage(file), IoError);
    EXPECT_ANY_THROW(images_detail::readWithOpenImageIO(file));
  }
}

TEST(CodecParity, ASmallJpegClaimingAHugeImageReservesLittleBeforeItsRows) {
  // huge_dimensions.jpg: a 16 x 12 JPEG's header rewritten to 14300 x 14300
  // (613M samples, under the 2^30 limit; 2.4 GB as floats). Found by
  // scripts/fuzz.sh (image target) as an out-of-memory before the first row.
  constexpr std::size_t kHuge = std::size_t(14300) * 14300 * 3;
  EXPECT_EQ(images_detail::initialReserve(kHuge, 862), 862u * 256 + (std::size_t(4) << 20));
  // A photograph's file holds far more than 1 byte per 256 samples: all of it
  // is reserved at once (1280 x 850 RGB in 150 KB; 4K in 2 MB).
  EXPECT_EQ(images_detail::initialReserve(1280 * 850 * 3, 150000), 1280u * 850 * 3);
  EXPECT_EQ(images_detail::initialReserve(3840 * 2160 * 3, 2000000), 3840u * 2160 * 3);
  // Tiny images are reserved whole whatever their file's size.
  EXPECT_EQ(images_detail::initialReserve(64 * 64 * 3, 10), 64u * 64 * 3);
  EXPECT_EQ(images_detail::initialReserve(kHuge, std::size_t(-1)), kHuge);  // no overflow
  const fs::path file = test::testData() / "bad" / "images" / "huge_dimensions.jpg";
  EXPECT_THROW(readImage(file), IoError);
}

TEST(CodecParity, AJpegThatGrowsPastItsReserveDecodesWhole) {
  // A flat grey JPEG, arithmetic-coded, holds far more than 256 samples per
  // byte, so its buffer grows row by row past the initial reserve: every row
  // must still arrive, and exactly the image's samples be held.
  test::TempDir dir;
  JpegLayout layout{"flat", 1, JCS_GRAYSCALE};
  layout.arithmetic = true;
  layout.flat = true;
  writeJpeg(dir / "flat.jpg", layout, 3072, 3072);
  const std::size_t samples = std::size_t(3072) * 3072;
  const std::size_t bytes = fs::file_size(dir / "flat.jpg");
  ASSERT_LT(images_detail::initialReserve(samples, bytes), samples) << bytes << " bytes";
  const Image back = readImage(dir / "flat.jpg");
  EXPECT_EQ(back.width, 3072);
  EXPECT_EQ(back.pixels.size(), samples);
  EXPECT_EQ(back.pixels.capacity(), samples);
  EXPECT_EQ(back.pixels, std::vector<float>(samples, 128.0f / 255.0f));
}
TEST(CodecParity, WhatWeWriteOpenImageIOReadsTheSame) {
  test::TempDir dir;
  for (int channels = 1; channels <= 4; ++channels)
    for (BitDepth depth : {BitDepth::U8, BitDepth::U16}) {
      SCOPED_TRACE(std::to_string(channels) + " channels, " + toString(depth));
      const uint32_t levels = depth == BitDepth::U16 ? 65535 : 255;
      const Image img =
          test::quantisedNoise(31, 19, channels, levels, 5u + channels, Encoding::SRGB);
      WriteOptions o;
      o.depth = depth;
      writeImage(dir / "w.png", img, o);
      EXPECT_EQ(images_detail::readWithOpenImageIO(dir / "w.png").pixels, img.pixels);
      WriteOptions lin = o;
      lin.encoding = Encoding::Linear;
      Image linear = img;
      linear.encoding = Encoding::Linear;
      writeImage(dir / "l.png", linear, lin);
      const Image back = images_detail::readWithOpenImageIO(dir / "l.png");
      EXPECT_EQ(back.encoding, Encoding::Linear);
      EXPECT_EQ(back.pixels, linear.pixels);
    }
  for (int channels : {1, 3}) {
    const Image img = test::quantisedNoise(40, 24, channels, 8, 3, Encoding::SRGB);
    writeImage(dir / "w.jpg", img);
    expectSameAsOpenImageIO(dir / "w.jpg");
  }
}

}  // namespace
}  // namespace vfd
