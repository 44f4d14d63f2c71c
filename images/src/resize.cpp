#include "vfd/images/resize.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/thread_limit.hpp"
#include "vfd/images/colour.hpp"
#include "vfd/images/thread_pools.hpp"

namespace vfd {

namespace {

/// One OpenCV resize of an interleaved float buffer; each axis gets area
/// averaging when it shrinks and bicubic interpolation when it grows, so a
/// mixed resize (one side shrinking, the other growing) runs one axis at a time.
cv::Mat resampled(const cv::Mat& src, int width, int height) {
  const bool shrinkX = width <= src.cols;
  const bool shrinkY = height <= src.rows;
  cv::Mat out;
  if (shrinkX == shrinkY) {
    cv::resize(src, out, cv::Size(width, height), 0, 0, shrinkX ? cv::INTER_AREA : cv::INTER_CUBIC);
    return out;
  }
  cv::Mat tmp;
  cv::resize(src, tmp, cv::Size(width, src.rows), 0, 0, shrinkX ? cv::INTER_AREA : cv::INTER_CUBIC);
  cv::resize(tmp, out, cv::Size(width, height), 0, 0, shrinkY ? cv::INTER_AREA : cv::INTER_CUBIC);
  return out;
}

}  // namespace

Image resize(const Image& image, int width, int height, const ResizeOptions& options) {
  if (image.empty() || image.width <= 0 || image.height <= 0)
    throw InvalidInputError("resize: empty image");
  if (image.channels < 1 || image.channels > 4)
    throw InvalidInputError("resize: image has " + std::to_string(image.channels) +
                            " channels (use 1-4)");
  if (width < 1 || height < 1)
    throw InvalidInputError("resize: target size " + std::to_string(width) + " x " +
                            std::to_string(height) + " is not positive");
  if (width == image.width && height == image.height) return image;

  const bool decode = options.linear_light && image.encoding == Encoding::SRGB;
  Image work = decode ? toLinear(image) : image;
  const int n = work.channels;
  const int colour = colourChannels(work);
  const bool premultiply = options.premultiply_alpha && hasAlpha(work);
  const size_t inPixels = static_cast<size_t>(work.width) * work.height;
  if (premultiply)
    for (size_t p = 0; p < inPixels; ++p)
      for (int c = 0; c < colour; ++c) work.pixels[p * n + c] *= work.pixels[p * n + colour];

  const cv::Mat src(work.height, work.width, CV_MAKETYPE(CV_32F, n), work.pixels.data());
  limitImageThreads(threadLimit());  // --threads caps OpenCV's pool too
  const cv::Mat dst = resampled(src, width, height);

  Image out(width, height, n, work.encoding);
  std::copy_n(dst.ptr<float>(0), out.pixels.size(), out.pixels.begin());  // dst is continuous
  if (hasAlpha(out)) {
    const size_t outPixels = static_cast<size_t>(width) * height;
    for (size_t p = 0; p < outPixels; ++p) {
      float& a = out.pixels[p * n + colour];
      a = std::clamp(a, 0.0f, 1.0f);
      if (!premultiply) continue;
      for (int c = 0; c < colour; ++c) {
        float& v = out.pixels[p * n + c];
        v = a > 1e-6f ? v / a : 0.0f;
      }
    }
  }
  return decode ? toSrgb(out) : out;
}

Image fitWithin(const Image& image, int maxSide, const ResizeOptions& options) {
  if (image.empty() || image.width <= 0 || image.height <= 0)
    throw InvalidInputError("fitWithin: empty image");
  if (maxSide < 1)
    throw InvalidInputError("fitWithin: maximum side " + std::to_string(maxSide) + " < 1");
  const int longest = std::max(image.width, image.height);
  if (longest <= maxSide) return image;
  const double s = static_cast<double>(maxSide) / longest;
  const int w = std::max(1, static_cast<int>(std::lround(image.width * s)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height * s)));
  return resize(image, std::min(w, maxSide), std::min(h, maxSide), options);
}

}  // namespace vfd
