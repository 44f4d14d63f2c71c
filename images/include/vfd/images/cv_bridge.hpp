#pragma once
// Conversion between vfd::Image and cv::Mat.
//
// Channel order: vfd::Image stores RGB and RGBA; OpenCV's convention (imread,
// imshow, cvtColor's COLOR_BGR2*) is BGR and BGRA. toMat() therefore swaps R
// and B for 3- and 4-channel images and fromMat() swaps them back; grey and
// grey+alpha are unchanged. A Mat from toMat() can be handed to any OpenCV
// function expecting BGR; one built by hand in RGB order must be converted
// with cv::cvtColor(m, m, cv::COLOR_RGB2BGR) first.
//
// Value scaling: CV_8U holds v * 255 and CV_16U v * 65535 (rounded, clamped to
// the type's range); CV_32F holds the samples unchanged. The encoding (sRGB or
// linear) is not stored in a Mat: fromMat() takes it as an argument.
#include <opencv2/core/mat.hpp>

#include "vfd/images/image.hpp"

namespace vfd {

/// The image as a cv::Mat of the given depth (CV_8U, CV_16U or CV_32F) with
/// image.channels channels, in OpenCV's BGR(A) order.
/// Throws InvalidInputError for another depth, an empty image or a channel
/// count outside 1..4.
cv::Mat toMat(const Image& image, int depth = CV_32F);

/// The Mat (CV_8U, CV_16U, CV_32F or CV_64F; 1-4 channels, BGR(A) order) as an
/// Image with the given encoding; integer depths are scaled to [0, 1].
/// Throws InvalidInputError for another depth or channel count, or an empty Mat.
Image fromMat(const cv::Mat& mat, Encoding encoding);

}  // namespace vfd
