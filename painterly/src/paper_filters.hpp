#pragma once
// Internal: the two image filters of the paper's definitions (Hertzmann 1998:
// the reference blurred with a Gaussian of sigma = f_sigma * R, and the
// Sobel gradient of its luminance), computed by OpenCV in the plugin
// libvfd_painterly_cv.so (paper_filters_plugin.cpp). paint() loads it on the
// first layer that uses one of them, so the author's reference, which has
// filters of its own (author/author_blur.hpp, stroke_tracing.hpp), never
// loads OpenCV and the libraries it pulls in. Both sides are built from this
// header by the same build.
namespace vfd::painterly::paper_filters {

struct Api {
  /// dst = src blurred with a k x k Gaussian of standard deviation sigma
  /// (OpenCV's GaussianBlur, borders reflected without repeating the edge):
  /// height x width pixels of 3 floats, row-major, dst != src. At most
  /// `threads` threads (the caller included).
  void (*gaussian_blur)(const float* src, float* dst, int width, int height, int k, double sigma,
                        int threads);
  /// The luminance lum = 0.299 r + 0.587 g + 0.114 b of `rgb` (3 floats a
  /// pixel) and its 3x3 Sobel derivatives / 8 along x and y, borders
  /// replicated: width x height floats each. At most `threads` threads.
  void (*luminance_gradient)(const float* rgb, int width, int height, float* lum, float* gx,
                             float* gy, int threads);
};

/// The plugin's functions, loading it on first use. Thread-safe. Throws
/// vfd::Error naming the module when it cannot be loaded.
const Api& api();

}  // namespace vfd::painterly::paper_filters

/// The plugin's one exported symbol (looked up by name, with C linkage: the
/// name is the plugin interface, hence not camelBack).
// NOLINTNEXTLINE(readability-identifier-naming)
extern "C" const vfd::painterly::paper_filters::Api* vfd_painterly_cv_api();
