#include "vfd/studio/autosave.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "vfd/core/utilities/atomic_file.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

namespace {

fs::path stateFolder() {
  if (const char* s = std::getenv("XDG_STATE_HOME"); s && *s) return fs::path(s) / "vfd";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".local/state/vfd";
  return fs::temp_directory_path() / "vfd";
}

}  // namespace

fs::path autosavePath(const fs::path& document) {
  if (document.empty()) return stateFolder() / "untitled.autosave.json";
  return document.parent_path() / ("." + document.filename().string() + ".autosave.json");
}

void writeAutosave(const fs::path& document, const std::string& text) {
  const fs::path side = autosavePath(document);
  if (document.empty()) {
    std::error_code ec;
    fs::create_directories(side.parent_path(), ec);
    if (ec) throw IoError(side.parent_path().string() + ": " + ec.message());
  }
  writeTextAtomically(side, text);
}

std::optional<std::string> pendingRestore(const fs::path& document,
                                          const std::string& document_text) {
  std::ifstream in(autosavePath(document), std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().empty() || text.str() == document_text) return std::nullopt;
  return text.str();
}

void discardAutosave(const fs::path& document) {
  std::error_code ec;
  fs::remove(autosavePath(document), ec);
}

}  // namespace vfd::studio
