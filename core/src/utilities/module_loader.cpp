#include "vfd/core/utilities/module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <mutex>

#include "vfd/core/utilities/errors.hpp"

#ifndef VFD_MODULE_DIR
#define VFD_MODULE_DIR ""
#endif

namespace vfd {

namespace fs = std::filesystem;

std::vector<fs::path> moduleSearchPath() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("VFD_MODULE_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) dirs.push_back(exe.parent_path().parent_path() / "modules");
  if (*VFD_MODULE_DIR) dirs.emplace_back(VFD_MODULE_DIR);
  return dirs;
}

void* moduleSymbol(const std::string& file, const std::string& symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;  // never closed: code stays valid
  const std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[file];
  std::string tried, why;
  if (!handle) {
    for (const fs::path& dir : moduleSearchPath()) {
      const fs::path path = dir / file;
      tried += (tried.empty() ? "" : ", ") + dir.string();
      if (::access(path.c_str(), R_OK) != 0) continue;
      handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      const char* message = ::dlerror();
      why = message ? message : "dlopen failed";
    }
  }
  if (!handle)
    throw Error(file + ": cannot load this part of vfd (" +
                (why.empty() ? "not found in " + (tried.empty() ? "(no folder)" : tried) : why) +
                "; set VFD_MODULE_DIR to the folder holding it)");
  ::dlerror();
  void* address = ::dlsym(handle, symbol.c_str());
  if (!address) throw Error(file + ": has no symbol " + symbol + " (a module of another build?)");
  return address;
}

}  // namespace vfd
