// The bundled samples (images/samples): every file is licensed in LICENSES,
// every listed file exists and reads, and the folder stays small.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "test_support.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd {
namespace {

namespace fs = std::filesystem;

/// File name -> its LICENSES entry (the indented lines under the name).
std::map<std::string, std::string> licenseEntries(const fs::path& licenses) {
  std::map<std::string, std::string> entries;
  std::ifstream in(licenses);
  std::string line, current;
  while (std::getline(in, line)) {
    const bool isName = !line.empty() && line[0] != ' ' && line.find(' ') == std::string::npos &&
                        (line.ends_with(".png") || line.ends_with(".jpg"));
    if (isName) {
      current = line;
      entries[current];
    } else if (!current.empty() && !line.empty() && line[0] == ' ') {
      entries[current] += line + "\n";
    } else {
      current.clear();
    }
  }
  return entries;
}

TEST(Samples, EveryFileIsLicensedFreelyAndReads) {
  const fs::path dir = test::sourceDir() / "images" / "samples";
  const auto entries = licenseEntries(dir / "LICENSES");
  ASSERT_GE(entries.size(), 8u);
  uintmax_t total = 0;
  size_t images = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    total += fs::file_size(e.path());
    if (name == "LICENSES") continue;
    ++images;
    SCOPED_TRACE(name);
    ASSERT_TRUE(entries.count(name)) << name << " has no LICENSES entry";
    const std::string& entry = entries.at(name);
    for (const char* field : {"Package:", "Path:", "License:", "Conversion:"})
      EXPECT_NE(entry.find(field), std::string::npos) << "missing " << field;
    const bool free =
        entry.find("CC0") != std::string::npos || entry.find("public domain") != std::string::npos;
    EXPECT_TRUE(free) << "only CC0 / public-domain files may be bundled";
    EXPECT_EQ(entry.find("GPL"), std::string::npos);
    const Image img = readImage(e.path());
    EXPECT_GE(std::min(img.width, img.height), 256);
    EXPECT_TRUE(img.channels == 1 || img.channels == 3);
  }
  EXPECT_EQ(images, entries.size()) << "LICENSES lists files that are not there";
  EXPECT_LT(total, 2u * 1024 * 1024) << "keep images/samples under 2 MB";
}

TEST(Samples, CatFaceIsTheSharedPhotoUnchanged) {
  VFD_REQUIRE_SHARED_DATA();
  const Image bundled = readImage(test::sourceDir() / "images" / "samples" / "cat_chelsea.png");
  const Image shared = readImage(test::sharedData() / "photos" / "cat_chelsea.png");
  EXPECT_EQ(bundled.pixels, shared.pixels);
}

}  // namespace
}  // namespace vfd
