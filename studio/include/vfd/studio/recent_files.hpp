#pragma once
// The studio's recent documents, most recent first, kept in
// $XDG_CONFIG_HOME/vfd/studio.json (default ~/.config/vfd) as
// {"recent": ["/abs/path.json", ...]}.
#include <cstddef>
#include <filesystem>
#include <vector>

namespace vfd::studio {

class RecentFiles {
 public:
  static constexpr std::size_t kMaxEntries = 10;

  /// Reads the list from `file` (default: the config file above). A missing
  /// or corrupt file gives an empty list and no error.
  explicit RecentFiles(std::filesystem::path file = defaultFile());
  static std::filesystem::path defaultFile();

  /// Puts `document` first (absolute, normalised; an earlier entry for the
  /// same file is removed), keeps kMaxEntries, and writes the list atomically.
  /// A write failure is ignored: the list is a convenience.
  void add(const std::filesystem::path& document);
  const std::vector<std::filesystem::path>& entries() const { return entries_; }

 private:
  std::filesystem::path file_;
  std::vector<std::filesystem::path> entries_;
};

}  // namespace vfd::studio
