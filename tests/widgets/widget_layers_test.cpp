// The widget folders are one library, so no link graph keeps them layered;
// this test does (issue 22): two folders that include each other can only be
// built, tested and understood together, and such a pair grows worse bugs
// than either alone (the timelines and the replay did, until the hand
// selector moved into widgets/replay; the labeling and the replay, until the
// segment track took the AOI rows as engine types).

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;

// Folder → the widget folders its sources include, with one example each.
std::map<std::string, std::map<std::string, std::string>> FolderIncludes(const fs::path& widgets) {
  const std::regex include(R"(^\s*#\s*include\s*"widgets/([a-z_]+)/)");
  std::map<std::string, std::map<std::string, std::string>> edges;
  for (const auto& entry : fs::recursive_directory_iterator(widgets)) {
    const auto ext = entry.path().extension();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string folder = fs::relative(entry.path(), widgets).begin()->string();
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, include) || m[1] == folder) continue;
      edges[folder].try_emplace(m[1], fs::relative(entry.path(), widgets).string() + ":" + std::to_string(n));
    }
  }
  return edges;
}

TEST(WidgetLayersTest, NoTwoWidgetFoldersIncludeEachOther) {
  const auto edges = FolderIncludes(intentscope::testing::SourceDir() / "widgets");
  ASSERT_TRUE(edges.contains("mainwindow")) << "widget sources not found";
  for (const auto& [a, to] : edges) {
    for (const auto& [b, where] : to) {
      if (a >= b) continue;
      const auto back = edges.find(b);
      if (back == edges.end() || !back->second.contains(a)) continue;
      ADD_FAILURE() << "widgets/" << a << " and widgets/" << b << " include each other: " << where << " and "
                    << back->second.at(a);
    }
  }
}

TEST(WidgetLayersTest, TheTimelinesIncludeNothingOfTheReplay) {
  const auto edges = FolderIncludes(intentscope::testing::SourceDir() / "widgets");
  ASSERT_TRUE(edges.contains("replay")) << "widget sources not found";
  EXPECT_TRUE(edges.at("replay").contains("timeline")) << "the replay drives the timelines' models";
  const auto timeline = edges.find("timeline");
  ASSERT_NE(timeline, edges.end()) << "the timelines include the playback's trial time";
  EXPECT_FALSE(timeline->second.contains("replay")) << timeline->second.at("replay");
}

}  // namespace
