// Every command that takes a STUDY accepts `demo`: the built-in simulated
// study in the user's data directory, generated on first use. Run with
// XDG_DATA_HOME in a temporary directory, so the test generates its own
// demo (≈ 360 MB, a few seconds) and never touches the user's.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/run_command.h"

namespace intentscope {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

class CliDemoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = fs::temp_directory_path() / ("intentscope-cli-demo-" + std::to_string(::getpid()));
    fs::remove_all(data_);
    fs::create_directories(data_);
  }
  void TearDown() override { fs::remove_all(data_); }
  testing::CommandResult Cli(const std::string& arguments) const {
    return RunCommand("XDG_DATA_HOME='" + data_.string() + "' " + kCli + " " + arguments);
  }
  fs::path data_;
};

TEST_F(CliDemoTest, InfoAndFeaturesTakeTheDemoStudy) {
  const auto info = Cli("info demo");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_THAT(info.output, HasSubstr("10 participants, 1440 trials"));
  EXPECT_TRUE(fs::exists(data_ / "intentscope" / "demo-study" / "study.json"));

  const fs::path csv = data_ / "right.csv";
  const auto features = Cli("features demo --hand right --out '" + csv.string() + "'");
  ASSERT_EQ(features.exit_code, 0) << features.output;
  EXPECT_THAT(features.output, HasSubstr("of 1440 trials"));
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ',') + 1, 32) << header;  // trial, time, hand, gs, 14 AOI, 14 TPA
  EXPECT_THAT(features.output, HasSubstr(", 32 columns in"));
}

}  // namespace
}  // namespace intentscope
