#pragma once
// Shared pieces of the studio's tests: the bundled test design and a scoped
// environment variable (autosave and recent files live under XDG folders).
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "test_support.hpp"
#include "vfd/core/document/design_io.hpp"

namespace vfd::test {

inline std::filesystem::path studioDesign(const std::string& name) {
  return sourceDir() / "tests/studio/designs" / name;
}

/// Sets an environment variable for the scope, restoring the old value after.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    if (value)
      ::setenv(name_.c_str(), value->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

}  // namespace vfd::test
