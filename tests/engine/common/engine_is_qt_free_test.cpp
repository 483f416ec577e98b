// The engine must never include Qt (issue 2; docs/ARCHITECTURE.md). CMake checks the link
// graph at configure time; this test checks the sources, so a stray
// #include <QString> in a header-only corner fails the suite too.

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/shared_data.h"

namespace {

TEST(EngineIsQtFreeTest, NoEngineSourceIncludesQt) {
  const std::regex qt_include(R"(^\s*#\s*include\s*[<"](Q[A-Za-z]|Qt[A-Za-z]*/))");
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(intentscope::testing::SourceDir() / "engine")) {
    const auto ext = entry.path().extension();
    if (ext != ".h" && ext != ".cpp") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      EXPECT_FALSE(std::regex_search(line, qt_include)) << entry.path() << ":" << n << " includes Qt: " << line;
    }
  }
  EXPECT_GT(files, 5) << "engine sources not found";
}

}  // namespace
