#include "vfd/images/thread_pools.hpp"

#include <opencv2/core/utility.hpp>

namespace vfd {

void limitImageThreads(int n) {
  // OpenCV: a count of 1 runs every parallel_for_ body on the caller; a
  // negative count is "the default".
  cv::setNumThreads(n > 0 ? n : -1);
}

}  // namespace vfd
