#include "vfd/studio/document_file.hpp"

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

}  // namespace vfd::studio
