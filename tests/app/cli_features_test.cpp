// End-to-end: simulate a 1-participant study, then `intentscope-cli features`
// on it, as a researcher would; checks the CSV's header, rows and values.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/run_command.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

class CliFeaturesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("intentscope-cli-features-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const auto r = RunCommand(kCli + " simulate --out " + (dir_ / "study").string() +
                              " --participants 1 --trials-per-block 2 --seed 3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static std::filesystem::path dir_;
};

std::filesystem::path CliFeaturesTest::dir_;

TEST_F(CliFeaturesTest, WritesOneRowPerFrameWithNamedColumns) {
  const auto out = dir_ / "features.csv";
  const auto r = RunCommand(kCli + " features " + (dir_ / "study").string() + " --out " + out.string() +
                            " --hand acting --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("of 8 trials"));
  std::ifstream in(out);
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  const std::vector<std::string> columns = Split(header);
  ASSERT_EQ(columns.size(), 4u + 14u + 14u);
  EXPECT_EQ(columns[0], "trial");
  EXPECT_EQ(columns[3], "gs");
  EXPECT_THAT(columns, ::testing::Contains("aoi_a3"));
  EXPECT_THAT(columns, ::testing::Contains("aoi_hand_left"));
  EXPECT_THAT(columns, ::testing::Contains("aoi_hand_right"));
  EXPECT_THAT(columns, ::testing::Contains("tpa_b5"));
  std::size_t rows = 0;
  bool saw_left = false, saw_right = false;
  for (std::string line; std::getline(in, line); ++rows) {
    const std::vector<std::string> cells = Split(line);
    ASSERT_EQ(cells.size(), columns.size()) << line;
    saw_left = saw_left || cells[2] == "left";
    saw_right = saw_right || cells[2] == "right";
    ASSERT_TRUE(cells[3] == "0" || cells[3] == "1") << line;
    double aoi_sum = 0.0;
    for (std::size_t c = 4; c < 18; ++c) aoi_sum += std::stod(cells[c]);
    ASSERT_TRUE(aoi_sum == 0.0 || std::abs(aoi_sum - 1.0) < 1e-4) << line;
  }
  EXPECT_GT(rows, 8u * 120u);          // > 1 s per trial at 120 Hz
  EXPECT_TRUE(saw_left && saw_right);  // handover blocks switch hands
}

// Exact cylinders and discs move gaze mass that a box's corners took: AOI
// values change, and nothing else does.
TEST_F(CliFeaturesTest, ExactAoiShapesChangeTheAoiColumnsOnly) {
  std::vector<std::vector<std::string>> tables[2];
  for (int exact = 0; exact < 2; ++exact) {
    const auto out = dir_ / (exact ? "exact.csv" : "boxes.csv");
    const auto r = RunCommand(kCli + " features " + (dir_ / "study").string() + " --out " + out.string() +
                              " --aoi-shapes " + (exact ? "exact" : "boxes"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out);
    for (std::string line; std::getline(in, line);) tables[exact].push_back(Split(line));
  }
  ASSERT_EQ(tables[0].size(), tables[1].size());
  int aoi_differs = 0;
  for (std::size_t r = 0; r < tables[0].size(); ++r) {
    ASSERT_EQ(tables[0][r].size(), tables[1][r].size());
    for (std::size_t c = 0; c < tables[0][r].size(); ++c) {
      if (c >= 4 && c < 18) {
        aoi_differs += tables[0][r][c] != tables[1][r][c];
      } else {
        ASSERT_EQ(tables[0][r][c], tables[1][r][c]) << "row " << r << " column " << tables[0][0][c];
      }
    }
  }
  EXPECT_GT(aoi_differs, 100);
}

TEST_F(CliFeaturesTest, RejectsUnknownAoiShapes) {
  const auto r = RunCommand(kCli + " features " + (dir_ / "study").string() + " --out " + (dir_ / "z.csv").string() +
                            " --aoi-shapes round");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("round"));
}

TEST_F(CliFeaturesTest, RejectsAnUnknownHand) {
  const auto r = RunCommand(kCli + " features " + (dir_ / "study").string() + " --out " + (dir_ / "x.csv").string() +
                            " --hand both");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("both"));
}

TEST_F(CliFeaturesTest, MissingStudyFailsWithItsName) {
  const auto r = RunCommand(kCli + " features /nonexistent/study --out " + (dir_ / "y.csv").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/study"));
}

}  // namespace
}  // namespace intentscope
