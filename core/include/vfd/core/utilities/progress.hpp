#pragma once
// Progress reporting for long operations. Library code calls the callback (if
// set) with a fraction in [0, 1] and a short stage label; the CLI turns it into
// a progress bar on stderr. Libraries never print. A callback does not throw:
// an operation is stopped through its options' cancel flag (cancel_flag.hpp).
#include <functional>
#include <string>

namespace vfd {

using ProgressFn = std::function<void(double fraction, const std::string& stage)>;

/// Calls fn when it is set.
inline void report(const ProgressFn& fn, double fraction, const std::string& stage) {
  if (fn) fn(fraction, stage);
}

}  // namespace vfd
