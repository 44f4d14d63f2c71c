// Files written by another library (OpenCV's imgcodecs, libpng/libtiff through
// a different code path) read back with the values and channel order that
// library meant, and OpenCV reads our files as we meant them.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "image_test_util.hpp"
#include "vfd/images/cv_bridge.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd {
namespace {

/// A Mat with a distinct value in every channel of every pixel.
cv::Mat patternMat(int depth, int channels) {
  cv::Mat m(5, 7, CV_MAKETYPE(depth, channels));
  const int maxV = depth == CV_16U ? 65535 : 255;
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      for (int c = 0; c < channels; ++c) {
        const int v = (37 * x + 101 * y + 59 * c + 11) * (maxV / 255) % (maxV + 1);
        if (depth == CV_16U)
          m.ptr<uint16_t>(y)[x * channels + c] = static_cast<uint16_t>(v);
        else
          m.ptr<uint8_t>(y)[x * channels + c] = static_cast<uint8_t>(v);
      }
  return m;
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(Interop, ReadsWhatOpenCvWrote) {
  test::TempDir dir;
  for (const char* ext : {".png", ".tif"})
    for (int depth : {CV_8U, CV_16U})
      for (int channels : {1, 3, 4}) {
        SCOPED_TRACE(std::string(ext) + " depth " + std::to_string(depth) + " " +
                     std::to_string(channels) + " channels");
        const cv::Mat bgr = patternMat(depth, channels);
        const auto file = dir / ("cv" + std::to_string(depth) + std::to_string(channels) + ext);
        ASSERT_TRUE(cv::imwrite(file.string(), bgr));
        const Image img = readImage(file);
        ASSERT_EQ(img.channels, channels);
        // fromMat's BGR -> RGB swap is what OpenCV means by its channel order.
        EXPECT_EQ(img.pixels, fromMat(bgr, Encoding::SRGB).pixels);
        if (channels == 3) {
          const float scale = depth == CV_16U ? 65535.0f : 255.0f;
          const float red =
              depth == CV_16U ? bgr.at<cv::Vec3w>(2, 3)[2] : bgr.at<cv::Vec3b>(2, 3)[2];
          EXPECT_EQ(img.at(3, 2, 0), red / scale);  // Image channel 0 is OpenCV's channel 2
        }
      }
}

TEST(Interop, OpenCvReadsWhatWeWrote) {
  test::TempDir dir;
  for (const char* ext : {".png", ".tif"})
    for (BitDepth depth : {BitDepth::U8, BitDepth::U16})
      for (int channels : {1, 3, 4}) {
        SCOPED_TRACE(std::string(ext) + " " + toString(depth) + " " + std::to_string(channels) +
                     " channels");
        const uint32_t levels = depth == BitDepth::U16 ? 65535 : 255;
        const Image img =
            test::quantisedNoise(9, 6, channels, levels, 77u + channels, Encoding::SRGB);
        const auto file =
            dir / ("ours" + std::string(toString(depth)) + std::to_string(channels) + ext);
        WriteOptions o;
        o.depth = depth;
        writeImage(file, img, o);
        const cv::Mat m = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(m.empty());
        const bool libtiffRgba =
            std::string(ext) == ".tif" && depth == BitDepth::U8 && channels == 4;
        if (!libtiffRgba) {
          EXPECT_TRUE(sameMat(m, toMat(img, depth == BitDepth::U16 ? CV_16U : CV_8U)));
          continue;
        }
        // OpenCV decodes 8-bit RGBA TIFFs through libtiff's TIFFReadRGBA,
        // which premultiplies a channel tagged unassociated alpha (as ours
        // is): expect exactly that, to the rounding of one code value.
        Image premultiplied = img;
        for (size_t p = 0; p < premultiplied.pixels.size(); p += 4)
          for (int c = 0; c < 3; ++c) premultiplied.pixels[p + c] *= premultiplied.pixels[p + 3];
        EXPECT_LE(cv::norm(m, toMat(premultiplied, CV_8U), cv::NORM_INF), 1.0);
      }
  // JPEG: OpenCV's decoder gives (nearly) what ours gives.
  const Image smooth = test::quantisedNoise(16, 16, 3, 4, 3, Encoding::SRGB);
  writeImage(dir / "ours.jpg", smooth);
  const cv::Mat j = cv::imread((dir / "ours.jpg").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(j.type(), CV_8UC3);
  EXPECT_LE(cv::norm(j, toMat(readImage(dir / "ours.jpg"), CV_8U), cv::NORM_INF), 2.0);
}

}  // namespace
}  // namespace vfd
