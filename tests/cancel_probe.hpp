#pragma once
// Cancellation probes shared by the apps' tests: a progress callback that sets
// a cancel flag at a chosen report, and the calling thread's CPU time, which
// measures the work done after the request whatever the machine's load (the
// tests run the operation with one thread, so all of its work is on the
// calling thread).
#include <time.h>

#include <functional>
#include <string>

#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/progress.hpp"

namespace vfd::test {

/// CPU time of the calling thread in milliseconds.
inline double threadCpuMilliseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/// Sets `flag` at the first report for which `when(fraction, stage)` holds;
/// counts the reports that come after it.
struct CancelProbe {
  CancelFlag flag{false};
  std::function<bool(double, const std::string&)> when = [](double, const std::string&) {
    return true;
  };
  double cpu_at_cancel = -1;
  int reports_after = 0;

  ProgressFn callback() {
    return [this](double fraction, const std::string& stage) {
      if (flag.load()) {
        ++reports_after;
      } else if (when(fraction, stage)) {
        cpu_at_cancel = threadCpuMilliseconds();
        flag = true;
      }
    };
  }
  /// CPU milliseconds of the calling thread since the flag was set.
  double cpuSinceCancel() const { return threadCpuMilliseconds() - cpu_at_cancel; }
};

/// CPU milliseconds of the calling thread that fn takes.
template <class F>
double cpuMillisecondsOf(F&& fn) {
  const double t0 = threadCpuMilliseconds();
  fn();
  return threadCpuMilliseconds() - t0;
}

}  // namespace vfd::test
