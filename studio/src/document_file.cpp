#include "vfd/studio/document_file.hpp"

#include <ctime>
#include <utility>

namespace vfd::studio {

DocumentFile::DocumentFile(std::filesystem::path path, std::string saved_text)
    : path_(std::move(path)), saved_text_(std::move(saved_text)) {}

bool DocumentFile::dirty(const std::string& current_text) const {
  return current_text != saved_text_;
}

void DocumentFile::saved(std::filesystem::path path, std::string text) {
  path_ = std::move(path);
  saved_text_ = std::move(text);
}

std::string DocumentFile::windowTitle(const std::string& current_text) const {
  const std::string name = untitled() ? "untitled" : path_.filename().string();
  return name + (dirty(current_text) ? "*" : "") + " \u2014 vfd studio";
}

std::filesystem::path DocumentFile::picturePath(const std::string& tag) const {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  const std::filesystem::path folder =
      untitled() ? std::filesystem::current_path() : std::filesystem::absolute(path_).parent_path();
  const std::string stem = untitled() ? std::string("untitled") : path_.stem().string();
  return folder / (stem + (tag.empty() ? "" : "-" + tag) + "-" + stamp + ".png");
}

}  // namespace vfd::studio
