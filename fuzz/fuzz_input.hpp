#pragma once
// Shared by the libFuzzer targets (issue 18): what a bad input may do, and a
// scratch file for readers that take a path.
//
// Contract under test: on any bytes a reader returns a result or throws
// InvalidInputError or IoError (the CLI's exit code 2, one error line). Any
// other exception, a crash, a sanitizer report, a leak or an allocation over
// libFuzzer's -malloc_limit_mb is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "vfd/core/utilities/errors.hpp"

namespace vfd::fuzz {

/// Runs f; the two bad-input exceptions are the expected outcome of bad bytes.
template <class F>
void expectResultOrBadInput(F&& f) {
  try {
    f();
  } catch (const InvalidInputError&) {
  } catch (const IoError&) {
  }
}

/// A file in /dev/shm (else the temporary folder) named for this process, with
/// the given extension, rewritten with each input's bytes.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& extension) {
    std::filesystem::path dir = "/dev/shm";
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) dir = std::filesystem::temp_directory_path();
    path_ = dir / ("vfd_fuzz_" + std::to_string(getpid()) + extension);
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  /// Replaces the file's content with data; returns its path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* out = std::fopen(path_.c_str(), "wb");
    if (!out) std::abort();
    if (size && std::fwrite(data, 1, size, out) != size) std::abort();
    std::fclose(out);
    return path_;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace vfd::fuzz
