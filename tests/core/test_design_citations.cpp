// Comments cite the design notes as "docs/design.md §N" (docs/style.md): every
// such citation in the project's code, scripts and docs names a section that
// docs/design.md has, and nothing cites the DESIGN.md that lived outside the
// repository.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

using vfd::test::readText;

namespace {

namespace fs = std::filesystem;

// Section numbers of the "## N. Title" headings, and "appendix" when there is
// a "## Appendix" heading.
std::set<std::string> sections(const std::string& design) {
  std::set<std::string> found;
  const std::regex heading(R"(^## (\d+)\.)"), appendix(R"(^## Appendix)");
  std::istringstream in(design);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, heading)) found.insert(m[1].str());
    if (std::regex_search(line, appendix)) found.insert("appendix");
  }
  return found;
}

// The project's own text files: the module, app, test, bench, script and docs
// folders (not build folders, which hold copies and generated files).
std::vector<fs::path> projectFiles(const fs::path& root) {
  static const std::set<std::string> kExtensions = {".hpp", ".cpp", ".h",  ".md",
                                                    ".txt", ".sh",  ".py", ".cmake"};
  std::vector<fs::path> files;
  for (const auto& top : fs::directory_iterator(root)) {
    const std::string name = top.path().filename().string();
    if (!top.is_directory() || name.rfind("build", 0) == 0 || name[0] == '.') continue;
    for (auto it = fs::recursive_directory_iterator(top.path());
         it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && it->path().filename().string().rfind("build", 0) == 0) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && kExtensions.count(it->path().extension().string()))
        files.push_back(it->path());
    }
  }
  for (const char* top : {"README.md", "CMakeLists.txt"})
    if (fs::exists(root / top)) files.push_back(root / top);
  return files;
}

TEST(DesignCitations, EveryCitedSectionExists) {
  const fs::path root = VFD_SOURCE_DIR;
  ASSERT_TRUE(fs::exists(root / "docs" / "design.md"));
  const std::set<std::string> have = sections(readText(root / "docs" / "design.md"));
  EXPECT_TRUE(have.count("4") && have.count("5") && have.count("6"));  // document, report, CLI

  const std::regex citation(R"(design\.md,? *(?:§ *(\d+)|(appendix)))", std::regex::icase);
  const std::regex old_file(R"(\bDESIGN\.md\b)");
  const std::vector<fs::path> files = projectFiles(root);
  ASSERT_GT(files.size(), 100u);
  int citations = 0;
  for (const fs::path& f : files) {
    const std::string text = readText(f);
    const std::string where = fs::relative(f, root).string();
    if (where == "tests/core/test_design_citations.cpp") continue;  // names what it looks for
    EXPECT_FALSE(std::regex_search(text, old_file))
        << where << " cites DESIGN.md; the design notes are docs/design.md";
    for (auto it = std::sregex_iterator(text.begin(), text.end(), citation);
         it != std::sregex_iterator(); ++it) {
      const std::string section = (*it)[1].matched ? (*it)[1].str() : "appendix";
      ++citations;
      EXPECT_TRUE(have.count(section))
          << where << " cites docs/design.md section " << section << ", which it does not have";
    }
  }
  EXPECT_GE(citations, 13);  // the code's citations of the document, report and CLI sections
}

}  // namespace
