// End-to-end test of `intentscope-cli spline`: JSON lines in, control points
// out, checked against MetaPost's own numbers (tests/data/hobby/).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "tests/support/shared_data.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

// Runs the command with `input` on stdin; returns stdout and stderr separately.
struct SplineRun {
  int exit_code = -1;
  std::vector<std::string> out_lines;
  std::string err;
};

SplineRun RunSpline(const std::string& input) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cli_spline_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  const auto in_path = dir / "in.jsonl", out_path = dir / "out.jsonl", err_path = dir / "err.txt";
  std::ofstream(in_path) << input;
  SplineRun run;
  // The subshell keeps RunCommand's trailing 2>&1 from merging the streams.
  run.exit_code = RunCommand("(" + kCli + " spline < " + in_path.string() + " > " + out_path.string() + " 2> " +
                             err_path.string() + ")")
                      .exit_code;
  std::ifstream out(out_path);
  for (std::string line; std::getline(out, line);) run.out_lines.push_back(line);
  std::stringstream err;
  err << std::ifstream(err_path).rdbuf();
  run.err = err.str();
  std::filesystem::remove_all(dir);
  return run;
}

TEST(CliSplineTest, MatchesMetaPostOnAGivenAndAFreeEndCase) {
  // tests/data/hobby/hobby_reference.txt, lines 1 (C-shaped) and 14 (curl 1),
  // and line 3 (tension 1.5).
  const SplineRun r = RunSpline(
      "{\"p0\":[0,0],\"d0\":[1,2],\"p1\":[10,0],\"d1\":[1,-2],\"tension\":1}\n"
      "{\"p0\":[0,0],\"d0\":[1,2],\"p1\":[10,0]}\n"
      "{\"p0\":[0,0],\"d0\":[1,2],\"p1\":[10,0],\"d1\":[1,-2],\"tension\":1.5}\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.out_lines.size(), 3u);
  const auto a = nlohmann::json::parse(r.out_lines[0]);
  EXPECT_NEAR(a["c0"][0].get<double>(), 2.0601132958329833, 1e-9);
  EXPECT_NEAR(a["c0"][1].get<double>(), 4.1202265916659657, 1e-9);
  EXPECT_NEAR(a["c1"][0].get<double>(), 7.9398867041670167, 1e-9);
  EXPECT_NEAR(a["c1"][1].get<double>(), 4.1202265916659657, 1e-9);
  const auto b = nlohmann::json::parse(r.out_lines[1]);
  EXPECT_NEAR(b["c1"][0].get<double>(), 7.9398867041670167, 1e-9);
  const auto c = nlohmann::json::parse(r.out_lines[2]);
  EXPECT_NEAR(c["c0"][0].get<double>(), 1.3734088638886552, 1e-9);
  EXPECT_NEAR(c["c1"][1].get<double>(), 2.74681772777731, 1e-9);
}

TEST(CliSplineTest, ThreeDimensionalCoplanarInputMatchesTheTwoDimensionalOne) {
  const SplineRun r = RunSpline("{\"p0\":[0,5,0],\"d0\":[1,5,2],\"p1\":[10,5,0],\"d1\":[1,5,-2]}\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.out_lines.size(), 1u);
  const auto a = nlohmann::json::parse(r.out_lines[0]);
  ASSERT_EQ(a["c0"].size(), 3u);
  // d0 = (1,5,2) is not in the y = 5 plane: its y part tilts the tangent, so
  // only check the output shape and that the ends stay put in x.
  EXPECT_GT(a["c0"][0].get<double>(), 0.0);
  const SplineRun planar = RunSpline("{\"p0\":[0,5,0],\"d0\":[1,0,2],\"p1\":[10,5,0],\"d1\":[1,0,-2]}\n");
  const auto p = nlohmann::json::parse(planar.out_lines.at(0));
  EXPECT_NEAR(p["c0"][0].get<double>(), 2.0601132958329833, 1e-9);
  EXPECT_NEAR(p["c0"][1].get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(p["c0"][2].get<double>(), 4.1202265916659657, 1e-9);
}

TEST(CliSplineTest, BadLinesAreReportedByNumberAndTheRestGoOn) {
  const SplineRun r = RunSpline(
      "{\"p0\":[0,0],\"d0\":[1,0],\"p1\":[3,0],\"d1\":[1,0]}\n"
      "this is not json\n"
      "\n"
      "{\"p0\":[0,0],\"d0\":[0,0],\"p1\":[3,0]}\n"
      "{\"p0\":[0,0,1],\"d0\":[1,0],\"p1\":[3,0]}\n"
      "{\"p0\":[0,0],\"d0\":[1,0],\"p1\":[3,0],\"tension\":0.5}\n"
      "{\"p0\":[0,0],\"d0\":[1,0],\"p1\":[3,0],\"d1\":[1,0]}\n");
  EXPECT_NE(r.exit_code, 0);
  ASSERT_EQ(r.out_lines.size(), 6u);  // the blank line 3 is skipped
  EXPECT_EQ(r.out_lines[1], "null");
  EXPECT_EQ(r.out_lines[2], "null");
  EXPECT_EQ(r.out_lines[3], "null");
  EXPECT_EQ(r.out_lines[4], "null");
  const auto first = nlohmann::json::parse(r.out_lines[0]);
  const auto last = nlohmann::json::parse(r.out_lines[5]);
  EXPECT_EQ(first, last);
  EXPECT_NEAR(first["c0"][0].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(first["c1"][0].get<double>(), 2.0, 1e-15);
  EXPECT_THAT(r.err, HasSubstr("<stdin>:2"));
  EXPECT_THAT(r.err, HasSubstr("<stdin>:4 (d0)"));
  EXPECT_THAT(r.err, HasSubstr("<stdin>:5"));
  EXPECT_THAT(r.err, HasSubstr("<stdin>:6 (tension)"));
  EXPECT_THAT(r.err, HasSubstr("4 of 6 lines failed"));
}

}  // namespace
}  // namespace intentscope
