#pragma once
// Shared helpers for the test executables.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

/// A command that refused its input: exit code 2, exactly one stderr line,
/// starting "error: ", and none of `outputs` written. R is the CLI runner's
/// result (app/cli_runner.hpp: exit_code, err, errLines()).
template <class R>
void expectBadInput(const R& r, const std::vector<std::filesystem::path>& outputs) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::filesystem::path& o : outputs) EXPECT_FALSE(std::filesystem::exists(o)) << o;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("error: ", 0), 0u) << lines[0];
}

template <class R>
void expectBadInput(const R& r, const std::filesystem::path& output) {
  expectBadInput(r, std::vector<std::filesystem::path>{output});
}

}  // namespace vfd::test

/// Skip the current test when ../shared/data is not present.
#define VFD_REQUIRE_SHARED_DATA()                                           \
  do {                                                                      \
    if (::vfd::test::sharedData().empty())                                  \
      GTEST_SKIP() << "../shared/data not found (" VFD_SHARED_DATA          \
                      "): this test needs the team's shared meshes/photos"; \
  } while (0)
