#pragma once
// Cooperative cancellation of long operations. The caller owns a flag and
// passes its address in the operation's options (`cancel`, null by default:
// the operation cannot be cancelled and each poll costs one null test). Any
// thread may set the flag; the operation polls it at points that bound the
// work done after the request (each options struct says which) and then
// throws CancelledError from the calling thread, returning nothing.
#include <atomic>
#include <string>

#include "vfd/core/utilities/errors.hpp"

namespace vfd {

using CancelFlag = std::atomic<bool>;

/// Whether `flag` is set (false when it is null).
inline bool cancelRequested(const CancelFlag* flag) noexcept {
  return flag != nullptr && flag->load(std::memory_order_relaxed);
}

/// Throws CancelledError("<what>: cancelled") when `flag` is set.
inline void throwIfCancelled(const CancelFlag* flag, const char* what) {
  if (cancelRequested(flag)) throw CancelledError(std::string(what) + ": cancelled");
}

}  // namespace vfd
