// libvfd_painterly_cv.so: the paper's Gaussian blur and luminance gradient
// through OpenCV (see paper_filters.hpp).
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <mutex>

#include "paper_filters.hpp"

namespace vfd::painterly::paper_filters {

namespace {

/// OpenCV's worker count for one call (its pool is process-wide, so the calls
/// are serialised).
class ThreadScope {
 public:
  explicit ThreadScope(int threads) : lock_(mutex()), saved_(cv::getNumThreads()) {
    if (threads > 0 && threads != saved_) cv::setNumThreads(threads);
  }
  ~ThreadScope() {
    if (cv::getNumThreads() != saved_) cv::setNumThreads(saved_);
  }
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  int saved_;
};

void gaussianBlur(const float* src, float* dst, int width, int height, int k, double sigma,
                  int threads) {
  const ThreadScope scope(threads);
  const cv::Mat in(height, width, CV_32FC3, const_cast<float*>(src));
  cv::Mat out(height, width, CV_32FC3, dst);
  cv::GaussianBlur(in, out, cv::Size(k, k), sigma, sigma, cv::BORDER_REFLECT_101);
}

void luminanceGradient(const float* rgb, int width, int height, float* lum, float* gx, float* gy,
                       int threads) {
  const ThreadScope scope(threads);
  const cv::Mat in(height, width, CV_32FC3, const_cast<float*>(rgb));
  cv::Mat l(height, width, CV_32F, lum), x(height, width, CV_32F, gx), y(height, width, CV_32F, gy);
  cv::transform(in, l, cv::Matx13f(0.299f, 0.587f, 0.114f));
  cv::Sobel(l, x, CV_32F, 1, 0, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
  cv::Sobel(l, y, CV_32F, 0, 1, 3, 1.0 / 8, 0, cv::BORDER_REPLICATE);
}

constexpr Api kApi{gaussianBlur, luminanceGradient};

}  // namespace

}  // namespace vfd::painterly::paper_filters

extern "C" __attribute__((visibility("default"))) const vfd::painterly::paper_filters::Api*
vfd_painterly_cv_api() {  // NOLINT(readability-identifier-naming): see paper_filters.hpp
  return &vfd::painterly::paper_filters::kApi;
}
