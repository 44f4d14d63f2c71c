#pragma once
// Shared helpers for the test executables.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vfd::test {

/// ../shared/data, or empty when the folder is absent.
inline std::filesystem::path sharedData() {
  const std::filesystem::path p(VFD_SHARED_DATA);
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

/// tests/data in the source tree.
inline std::filesystem::path testData() {
  return std::filesystem::path(VFD_TEST_DATA);
}

/// The repository root.
inline std::filesystem::path sourceDir() {
  return std::filesystem::path(VFD_SOURCE_DIR);
}

/// The whole file as bytes (empty when it cannot be read).
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace vfd::test

/// Skip the current test when ../shared/data is not present.
#define VFD_REQUIRE_SHARED_DATA()                                           \
  do {                                                                      \
    if (::vfd::test::sharedData().empty())                                  \
      GTEST_SKIP() << "../shared/data not found (" VFD_SHARED_DATA          \
                      "): this test needs the team's shared meshes/photos"; \
  } while (0)
