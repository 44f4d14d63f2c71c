// Dependencies inside core run one way: the ordered folder list at the top of
// core/CMakeLists.txt (between "# include-direction:" and "# end
// include-direction") says which folders a file may include, and every
// #include "..." under core/include and core/src is checked against it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

using vfd::test::readText;

namespace {

namespace fs = std::filesystem;

// The folders of the "# include-direction:" block, in order: a line
// "#   <folder>   <description>" (the folder three spaces after the '#';
// description continuation lines are indented further).
std::vector<std::string> folderOrder(const std::string& cmake) {
  std::vector<std::string> folders;
  std::istringstream in(cmake);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("# include-direction:", 0) == 0) {
      inside = true;
      continue;
    }
    if (line.rfind("# end include-direction", 0) == 0) break;
    if (!inside) continue;
    if (line.size() > 4 && line.compare(0, 4, "#   ") == 0 && line[4] != ' ')
      folders.push_back(line.substr(4, line.find(' ', 4) - 4));
  }
  return folders;
}

struct IncludeCheck {
  std::vector<std::string> order;     // folders, bottom first
  std::vector<std::string> problems;  // one line each
  int includes = 0;                   // project includes checked
  int files = 0;
};

// Checks every file under core_dir/include/vfd/core and core_dir/src against
// the order in core_dir/CMakeLists.txt.
IncludeCheck checkIncludes(const fs::path& core_dir) {
  IncludeCheck r;
  r.order = folderOrder(readText(core_dir / "CMakeLists.txt"));
  if (r.order.empty()) {
    r.problems.push_back("core/CMakeLists.txt has no include-direction list");
    return r;
  }
  std::map<std::string, int> rank;
  for (int i = 0; i < static_cast<int>(r.order.size()); ++i) rank[r.order[i]] = i;
  const fs::path pub = core_dir / "include" / "vfd" / "core";
  const fs::path src = core_dir / "src";
  const std::regex include_re(R"re(^\s*#\s*include\s*"([^"]+)")re");

  for (const auto& [root, is_public] : {std::pair{pub, true}, std::pair{src, false}}) {
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      const fs::path file = entry.path();
      const std::string ext = file.extension().string();
      if (ext != ".hpp" && ext != ".cpp" && ext != ".h") continue;
      ++r.files;
      const std::string where = fs::relative(file, core_dir.parent_path()).generic_string();
      const std::string folder = fs::relative(file.parent_path(), root).generic_string();
      if (!rank.count(folder)) {
        r.problems.push_back(where + ": folder '" + folder +
                             "' is not in the include-direction list");
        continue;
      }
      std::istringstream lines(readText(file));
      std::string line;
      int number = 0;
      while (std::getline(lines, line)) {
        ++number;
        std::smatch m;
        if (!std::regex_search(line, m, include_re)) continue;
        const std::string target = m[1];
        const std::string at = where + ":" + std::to_string(number) + ": \"" + target + "\"";
        std::string target_folder;
        if (target.rfind("vfd/core/", 0) == 0) {
          if (!fs::exists(pub / target.substr(9))) {
            r.problems.push_back(at + " names no public core header");
            continue;
          }
          target_folder = fs::path(target.substr(9)).parent_path().generic_string();
        } else if (target.rfind("vfd/", 0) == 0) {
          r.problems.push_back(at + ": core includes another module");
          continue;
        } else if (fs::exists(src / target) && target.find('/') != std::string::npos) {
          if (is_public) {
            r.problems.push_back(at + ": a public header includes an internal one");
            continue;
          }
          target_folder = fs::path(target).parent_path().generic_string();
        } else {
          r.problems.push_back(at + ": not a folder-qualified core header");
          continue;
        }
        ++r.includes;
        if (!rank.count(target_folder)) {
          r.problems.push_back(at + ": folder '" + target_folder + "' is not in the list");
        } else if (rank[target_folder] > rank[folder]) {
          r.problems.push_back(at + ": " + folder + " includes " + target_folder +
                               ", which comes after it");
        }
      }
    }
  }
  std::sort(r.problems.begin(), r.problems.end());
  return r;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(IncludeDirection, CoreIncludesPointDownTheFolderList) {
  const IncludeCheck r = checkIncludes(fs::path(VFD_SOURCE_DIR) / "core");
  const std::vector<std::string> expected{"utilities", "numerical", "mesh",
                                          "mesh/io",   "geodesics", "field",
                                          "analysis",  "editing",   "document"};
  EXPECT_EQ(r.order, expected);
  EXPECT_GT(r.files, 90);
  EXPECT_GT(r.includes, 200);
  EXPECT_TRUE(r.problems.empty()) << joined(r.problems);
}

// The checker itself on a small tree: one include down the list, one up, one
// from a public header to an internal one, one into an unlisted folder.
TEST(IncludeDirection, CheckerReportsIncludesThatPointUp) {
  const fs::path root =
      fs::temp_directory_path() / ("vfd_include_direction_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path core = root / "core";
  auto write = [&](const fs::path& rel, const std::string& text) {
    fs::create_directories((core / rel).parent_path());
    std::ofstream(core / rel) << text;
  };
  write("CMakeLists.txt",
        "# include-direction:\n#   low    the bottom\n#          more words\n#   high   the top\n"
        "# end include-direction\n");
  write("include/vfd/core/low/a.hpp", "#pragma once\n");
  write("include/vfd/core/high/b.hpp", "#pragma once\n#include \"vfd/core/low/a.hpp\"\n");
  write("include/vfd/core/low/c.hpp", "#pragma once\n#include \"vfd/core/high/b.hpp\"\n");
  write("src/low/d.hpp", "#pragma once\n");
  write("include/vfd/core/high/e.hpp", "#include \"low/d.hpp\"\n");
  write("src/high/f.cpp",
        "#include \"low/d.hpp\"\n#include <vector>\n#include \"vfd/core/high/b.hpp\"\n");
  write("src/other/g.cpp", "#include \"vfd/core/low/a.hpp\"\n");

  const IncludeCheck r = checkIncludes(core);
  fs::remove_all(root);
  EXPECT_EQ(r.order, (std::vector<std::string>{"low", "high"}));
  EXPECT_EQ(r.files, 7);
  EXPECT_EQ(r.includes, 4);  // b -> a, c -> b, f -> d, f -> b
  ASSERT_EQ(r.problems.size(), 3u) << joined(r.problems);
  EXPECT_NE(r.problems[0].find("core/include/vfd/core/high/e.hpp:1"), std::string::npos);
  EXPECT_NE(r.problems[0].find("public header includes an internal one"), std::string::npos);
  EXPECT_NE(r.problems[1].find("core/include/vfd/core/low/c.hpp:2"), std::string::npos);
  EXPECT_NE(r.problems[1].find("low includes high, which comes after it"), std::string::npos);
  EXPECT_NE(r.problems[2].find("core/src/other/g.cpp"), std::string::npos);
  EXPECT_NE(r.problems[2].find("'other' is not in the include-direction list"), std::string::npos);
}

}  // namespace
