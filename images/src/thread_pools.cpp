#include "vfd/images/thread_pools.hpp"

#include <opencv2/core/utility.hpp>

#include <atomic>
#include <climits>

namespace vfd {

void limitImageThreads(int n) {
  // OpenCV: a count of 1 runs every parallel_for_ body on the caller; a
  // negative count is "the default". Setting it rebuilds OpenCV's pool, so
  // only a change is passed on.
  static std::atomic<int> last{INT_MIN};
  const int count = n > 0 ? n : -1;
  if (last.exchange(count) != count) cv::setNumThreads(count);
}

}  // namespace vfd
