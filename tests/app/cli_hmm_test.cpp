// intentscope-cli hmm score|fit, end to end, against the hmmlearn 0.3.3
// reference outputs in ../shared/reference/hmmlearn/.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/json_file.h"
#include "engine/hmm/hmm_json.h"
#include "tests/support/run_command.h"
#include "tests/support/shared_data.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;
constexpr const char* kScoreCases = "reference/hmmlearn/score_cases.json";
constexpr const char* kFitCases = "reference/hmmlearn/fit_cases.json";

class CliHmmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("intentscope_cli_hmm_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const json& j) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << j.dump();
    return path;
  }

  static json Parse(const testing::CommandResult& r) {
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return json::parse(r.output);
  }

  std::filesystem::path dir_;
};

json ModelJson(const json& params, const std::string& type) {
  json j = params;
  j["n_components"] = params["startprob"].size();
  j["n_features"] = params["means"][0].size();
  j["covariance_type"] = type;
  return hmm::HmmToJson(hmm::HmmFromJson(j, "reference"));
}

void ExpectRel(double actual, double expected, double rel) { EXPECT_NEAR(actual, expected, rel * std::abs(expected)); }

TEST_F(CliHmmTest, ScoreMatchesHmmlearn) {
  INTENTSCOPE_REQUIRE_SHARED(kScoreCases);
  const json cases = ReadJsonFile(testing::SharedDir() / kScoreCases)["cases"];
  for (const json& c : cases) {
    json data = {{"sequences", json::array()}};
    for (const json& s : c["sequences"]) data["sequences"].push_back(s["X"]);
    const std::string model = Write("m.json", hmm::HmmToJson(hmm::HmmFromJson(c, "case")));
    const std::string d = Write("d.json", data);
    const json out = Parse(RunCommand(kCli + " hmm score --model " + model + " --data " + d + " --posteriors"));
    ASSERT_EQ(out["scores"].size(), c["sequences"].size());
    for (std::size_t i = 0; i < c["sequences"].size(); ++i) {
      const json& s = c["sequences"][i];
      ExpectRel(out["scores"][i], s["score"], 1e-10);
      ExpectRel(out["viterbi_logprob"][i], s["viterbi_logprob"], 1e-10);
      EXPECT_EQ(out["viterbi_paths"][i], s["viterbi_path"]) << c["name"] << " " << i;
      for (std::size_t t = 0; t < s["posteriors"].size(); ++t)
        for (std::size_t k = 0; k < s["posteriors"][t].size(); ++k)
          EXPECT_NEAR(out["posteriors"][i][t][k].get<double>(), s["posteriors"][t][k].get<double>(), 1e-9);
    }
    ExpectRel(out["total"], c["all_sequences_with_lengths"]["score"], 1e-10);
  }
}

TEST_F(CliHmmTest, ScoreWithoutPosteriorsOmitsThem) {
  json m = hmm::HmmToJson(hmm::GaussianHmm(2, 1));
  const json out = Parse(RunCommand(kCli + " hmm score --model " + Write("m.json", m) + " --data " +
                                    Write("d.json", {{"sequences", {{{0.0}, {1.0}}}}})));
  EXPECT_FALSE(out.contains("posteriors"));
  EXPECT_EQ(out["viterbi_paths"], json::parse("[[1, 0]]"));  // identical states: hmmlearn's ties
  ExpectRel(out["total"], 2 * -0.5 * std::log(2 * M_PI) - 0.5, 1e-12);
}

TEST_F(CliHmmTest, FitMatchesHmmlearnFromTheGivenStart) {
  INTENTSCOPE_REQUIRE_SHARED(kFitCases);
  const json c = ReadJsonFile(testing::SharedDir() / kFitCases)["cases"][0];
  json data = {{"sequences", json::array()}};
  std::size_t row = 0;
  for (std::size_t len : c["lengths"].get<std::vector<std::size_t>>()) {
    json seq = json::array();
    for (std::size_t t = 0; t < len; ++t) seq.push_back(c["X"][row++]);
    data["sequences"].push_back(seq);
  }
  const std::string init = Write("m0.json", ModelJson(c["init_params"], c["covariance_type"]));
  const std::string d = Write("d.json", data);
  const std::string out_path = (dir_ / "m.json").string();
  for (const char* tol : {"0", "-inf"}) {
    const json out = Parse(RunCommand(kCli + " hmm fit --init " + init + " --data " + d + " --n-iter 10 --tol=" + tol +
                                      " --out " + out_path));
    const json& expected = std::string(tol) == "0" ? c["monitor_history"] : c["fixed_iters_variant"]["monitor_history"];
    ASSERT_EQ(out["history"].size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) ExpectRel(out["history"][i], expected[i], 1e-10);
    EXPECT_EQ(out["iterations"], 10);
    EXPECT_EQ(out["converged"], false);  // neither run met its tolerance before n_iter
    const hmm::GaussianHmm fitted = hmm::LoadHmm(out_path);
    const json& fin = c["final"];
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 8; ++i)
        EXPECT_NEAR(fitted.means()(k, i), fin["means"][k][i].get<double>(),
                    1e-8 * std::abs(fin["means"][k][i].get<double>()));
      for (int j = 0; j < 4; ++j) EXPECT_NEAR(fitted.transmat()(k, j), fin["transmat"][k][j].get<double>(), 1e-8);
    }
  }
  // A generous tolerance stops early and says so.
  const json early =
      Parse(RunCommand(kCli + " hmm fit --init " + init + " --data " + d + " --n-iter 50 --tol 1 --out " + out_path));
  EXPECT_EQ(early["converged"], true);
  EXPECT_LT(early["iterations"].get<int>(), 50);
  // Without --n-iter and --tol: hmmlearn's defaults, the ones --help shows.
  const std::string defaults =
      RunCommand(kCli + " hmm fit --init " + init + " --data " + d + " --out " + out_path).output;
  EXPECT_EQ(defaults,
            RunCommand(kCli + " hmm fit --init " + init + " --data " + d + " --n-iter 10 --tol 0.01 --out " + out_path)
                .output);
  EXPECT_THAT(RunCommand(kCli + " hmm fit --help").output, HasSubstr("--n-iter INT:NONNEGATIVE=10 "));
}

TEST_F(CliHmmTest, ASequenceNoStateCanExplainIsAnErrorNotANullScore) {
  // Finite data so far from every state that the density is 0: this printed
  // {"scores":[null],…} with exit code 0.
  const std::string m = Write("m.json", hmm::HmmToJson(hmm::GaussianHmm(2, 1)));
  const auto r = RunCommand(kCli + " hmm score --model " + m + " --data " +
                            Write("d.json", {{"sequences", {{{0.0}, {0.5}}, {{0.0}, {1e200}}}}}));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("d.json (sequences[1][1])"));
  EXPECT_THAT(r.output, HasSubstr("density is 0"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("null")));
}

TEST_F(CliHmmTest, HostileJsonFailsWithItsPlaceInsteadOfCrashing) {
  const std::string d = Write("d.json", {{"sequences", {{{0.0, 1.0}}}}});
  const std::string deep = (dir_ / "deep.json").string();
  std::ofstream(deep) << std::string(100'000, '[') << std::string(100'000, ']');  // was a stack overflow
  auto r = RunCommand(kCli + " hmm score --model " + deep + " --data " + d);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("deep.json:1:65"));
  EXPECT_THAT(r.output, HasSubstr("nested deeper than 64 levels"));

  const std::string overflow = (dir_ / "overflow.json").string();
  std::ofstream(overflow) << "{\"n_components\": 1e400}";  // was a bare [json.exception.out_of_range.406]
  r = RunCommand(kCli + " hmm score --model " + overflow + " --data " + d);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("overflow.json:1:18 (n_components): invalid JSON: number 1e400 is out of the range"));
}

TEST_F(CliHmmTest, BadFilesFailNamingTheField) {
  json m = hmm::HmmToJson(hmm::GaussianHmm(2, 2));
  m["transmat"][1] = {0.7, 0.7};
  const std::string d = Write("d.json", {{"sequences", {{{0.0, 1.0}}}}});
  auto r = RunCommand(kCli + " hmm score --model " + Write("bad.json", m) + " --data " + d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("bad.json (transmat[1])"));

  const std::string good = Write("m.json", hmm::HmmToJson(hmm::GaussianHmm(2, 3)));
  r = RunCommand(kCli + " hmm score --model " + good + " --data " + d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("(sequences[0][0])"));
  EXPECT_THAT(r.output, HasSubstr("expected 3 features"));

  r = RunCommand(kCli + " hmm fit --init " + good + " --data " + Write("e.json", {{"sequences", {{{0.0, 1.0, "x"}}}}}) +
                 " --n-iter 3 --tol 0 --out " + (dir_ / "o.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("(sequences[0][0][2])"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "o.json"));

  r = RunCommand(kCli + " hmm score --model /nonexistent/m.json --data " + d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/m.json"));

  r = RunCommand(kCli + " hmm fit --init " + good + " --data " + d);  // missing options
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace
}  // namespace intentscope
