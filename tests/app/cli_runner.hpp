#pragma once
// Runs the built `vfd` binary (path in VFD_CLI_PATH) and captures its exit
// code, stdout and stderr.
#include <filesystem>
#include <string>
#include <vector>

namespace vfd::test {

struct CliResult {
  int exit_code = -1;  ///< exit status, or 128 + signal when killed by a signal
  std::string out;     ///< stdout
  std::string err;     ///< stderr
  /// stderr split into lines (without the newlines).
  std::vector<std::string> errLines() const;
};

/// Runs `vfd args...` in `cwd` (the current folder when empty), stdin closed.
CliResult runVfd(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});

/// A fresh empty folder under the system temp folder, removed on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Names of the entries in the folder (sorted).
  std::vector<std::string> entries() const;

 private:
  std::filesystem::path path_;
};

std::string readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, const std::string& text);

}  // namespace vfd::test
