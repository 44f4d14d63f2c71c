#include "vfd/studio/recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "vfd/core/utilities/atomic_file.hpp"

namespace vfd::studio {

namespace fs = std::filesystem;

fs::path RecentFiles::defaultFile() {
  if (const char* c = std::getenv("XDG_CONFIG_HOME"); c && *c)
    return fs::path(c) / "vfd/studio.json";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config/vfd/studio.json";
  return fs::temp_directory_path() / "vfd/studio.json";
}

RecentFiles::RecentFiles(fs::path file) : file_(std::move(file)) {
  std::ifstream in(file_);
  if (!in) return;
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  if (!doc.is_object() || !doc.contains("recent") || !doc["recent"].is_array()) return;
  for (const auto& e : doc["recent"])
    if (e.is_string() && entries_.size() < kMaxEntries) entries_.emplace_back(e.get<std::string>());
}

void RecentFiles::add(const fs::path& document) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(document), ec);
  if (ec) p = fs::absolute(document).lexically_normal();
  std::erase(entries_, p);
  entries_.insert(entries_.begin(), p);
  if (entries_.size() > kMaxEntries) entries_.resize(kMaxEntries);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : entries_) list.push_back(e.string());
  try {
    fs::create_directories(file_.parent_path(), ec);
    writeTextAtomically(file_, nlohmann::json{{"recent", list}}.dump(2) + "\n");
  } catch (const std::exception&) {  // a convenience: never fails the open
  }
}

}  // namespace vfd::studio
