#pragma once
// The file behind the studio's document: its path, the text last saved or
// opened, and the window title with the unsaved mark.
#include <filesystem>
#include <string>

namespace vfd::studio {

class DocumentFile {
 public:
  DocumentFile() = default;
  /// A document opened from `path` whose text on disk is `saved_text`.
  DocumentFile(std::filesystem::path path, std::string saved_text);

  const std::filesystem::path& path() const { return path_; }
  bool untitled() const { return path_.empty(); }
  /// True when `current_text` differs from what is on disk (for an untitled
  /// document: from what it was created with).
  bool dirty(const std::string& current_text) const;
  /// Records that `text` is now on disk at `path`.
  void saved(std::filesystem::path path, std::string text);
  /// "plane.json* — vfd studio", "untitled — vfd studio".
  std::string windowTitle(const std::string& current_text) const;
  /// A picture beside the document named after it and the local time:
  /// "<folder>/<stem>[-<tag>]-YYYYmmdd-HHMMSS.png" (the working folder and
  /// "untitled" for an untitled document). Screenshots and saved previews.
  std::filesystem::path picturePath(const std::string& tag = {}) const;

 private:
  std::filesystem::path path_;
  std::string saved_text_;
};

}  // namespace vfd::studio
