#pragma once
// Typed exceptions thrown at module boundaries. Every entry point documents
// which of these it throws. The CLI maps InvalidInputError and IoError to exit
// code 2 (bad input) and everything else to exit code 1 (run-time failure).
#include <stdexcept>
#include <string>

namespace vfd {

/// Base of every vfdesign exception.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller's input is wrong: a malformed file, a value out of range, a
/// design document that fails validation. The message names the file or JSON
/// path and the problem, in one line.
class InvalidInputError : public Error {
 public:
  using Error::Error;
};

/// A file could not be read or written (missing, unreadable, truncated,
/// unsupported format, disk full).
class IoError : public Error {
 public:
  using Error::Error;
};

/// A numerical solver failed (factorisation not positive definite, no
/// convergence). Indicates a bug or a degenerate input the checks missed.
class SolverError : public Error {
 public:
  using Error::Error;
};

/// An editing operation could not be carried out (no connecting orbit, region
/// not simply connected, ...). The field is left exactly as it was.
class EditError : public Error {
 public:
  using Error::Error;
};

/// The operation stopped because its options' cancel flag was set
/// (cancel_flag.hpp). Nothing it would have returned or written exists; its
/// inputs are unchanged (except one it was given to consume, as paint(Image&&)).
class CancelledError : public Error {
 public:
  using Error::Error;
};

}  // namespace vfd
