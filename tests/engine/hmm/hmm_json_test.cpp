#include "engine/hmm/hmm_json.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"

namespace intentscope::hmm {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

json Valid() {
  return json::parse(R"({
    "n_components": 2, "n_features": 2, "covariance_type": "full",
    "startprob": [0.25, 0.75],
    "transmat": [[0.9, 0.1], [0.0, 1.0]],
    "means": [[0.0, 1.0], [2.0, -1.5]],
    "covars": [[[1.0, 0.2], [0.2, 0.5]], [[2.0, 0.0], [0.0, 3.0]]]})");
}

// The InputError's field and message for a broken copy of Valid().
std::pair<std::string, std::string> Error(const json& j) {
  try {
    HmmFromJson(j, "m.json");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", "no error"};
}

TEST(HmmJsonTest, RoundTripsExactly) {
  const GaussianHmm m = HmmFromJson(Valid(), "m.json");
  EXPECT_EQ(m.transmat()(1, 0), 0.0);
  const json out = HmmToJson(m);
  EXPECT_EQ(out["schema_version"], kHmmSchemaVersion);
  const GaussianHmm back = HmmFromJson(json::parse(out.dump()), "again");
  EXPECT_EQ(back.startprob(), m.startprob());
  EXPECT_EQ(back.transmat(), m.transmat());
  EXPECT_EQ(back.means(), m.means());
  EXPECT_EQ(back.covars(), m.covars());
}

TEST(HmmJsonTest, DiagUsesVariances) {
  json j = Valid();
  j["covariance_type"] = "diag";
  j["covars"] = {{1.0, 0.5}, {2.0, 3.0}};
  const GaussianHmm m = HmmFromJson(j, "m.json");
  EXPECT_EQ(m.covariance_type(), CovarianceType::kDiag);
  EXPECT_EQ(m.covars()[1](1, 1), 3.0);
  EXPECT_EQ(HmmToJson(m)["covars"], j["covars"]);
}

TEST(HmmJsonTest, NamesTheOffendingField) {
  json j = Valid();
  j["transmat"][1] = {0.5, 0.6};
  EXPECT_EQ(Error(j).first, "transmat[1]");
  EXPECT_THAT(Error(j).second, HasSubstr("sums to 1.1"));
  j = Valid();
  j["covars"][1] = {{1.0, 2.0}, {2.0, 1.0}};
  EXPECT_EQ(Error(j).first, "covars[1]");
  EXPECT_THAT(Error(j).second, HasSubstr("positive definite"));
  j = Valid();
  j["covars"][0][0][1] = 0.3;
  EXPECT_THAT(Error(j).second, HasSubstr("not symmetric"));
  j = Valid();
  j["means"] = {{0.0, 1.0}};
  EXPECT_EQ(Error(j).first, "means");
  j = Valid();
  j["startprob"] = {0.5, 0.6};
  EXPECT_EQ(Error(j).first, "startprob");
  j = Valid();
  j.erase("covars");
  EXPECT_EQ(Error(j).first, "covars");
  EXPECT_THAT(Error(j).second, HasSubstr("missing field"));
  j = Valid();
  j["covariance_type"] = "tied";
  EXPECT_EQ(Error(j).first, "covariance_type");
  j = Valid();
  j["schema_version"] = 2;
  EXPECT_EQ(Error(j).first, "schema_version");
  j = Valid();
  j["means"][1][0] = "x";
  EXPECT_EQ(Error(j).first, "means[1][0]");
}

// A valid K-state, D-feature diag model (every array as big as it says).
json DiagModel(int K, int D) {
  json j = {{"n_components", K}, {"n_features", D}, {"covariance_type", "diag"}};
  j["startprob"] = std::vector<double>(static_cast<std::size_t>(K), 1.0 / K);
  j["transmat"] = std::vector<std::vector<double>>(static_cast<std::size_t>(K),
                                                   std::vector<double>(static_cast<std::size_t>(K), 1.0 / K));
  j["means"] = std::vector<std::vector<double>>(static_cast<std::size_t>(K),
                                                std::vector<double>(static_cast<std::size_t>(D), 0.0));
  j["covars"] = std::vector<std::vector<double>>(static_cast<std::size_t>(K),
                                                 std::vector<double>(static_cast<std::size_t>(D), 1.0));
  return j;
}

TEST(HmmJsonTest, CountsAreCheckedAgainstTheLimitsAndTheArraysBeforeAnyAllocation) {
  EXPECT_NO_THROW(HmmFromJson(DiagModel(kMaxFileComponents, kMaxFileFeatures), "m.json"));
  json j = Valid();
  j["n_components"] = 30000;  // used to allocate 6.9 GB before failing
  EXPECT_EQ(Error(j).first, "n_components");
  EXPECT_THAT(Error(j).second, HasSubstr("expected an integer from 1 to 64"));
  j = Valid();
  j["n_features"] = 3000;  // used to take 13 s and 1 GB
  EXPECT_EQ(Error(j).first, "n_features");
  j = Valid();
  j["n_components"] = 4294967298;  // would wrap to 2 as an int
  EXPECT_EQ(Error(j).first, "n_components");
  j = DiagModel(kMaxFileComponents, 2);
  j["covars"][63] = {1.0};  // the last array is the short one
  EXPECT_EQ(Error(j).first, "covars[63]");
  EXPECT_THAT(Error(j).second, HasSubstr("expected an array of 2 numbers"));
}

TEST(HmmJsonTest, NumericallyDegenerateModelsAreRejected) {
  // They loaded, and made `predict` run for minutes printing 300-digit scores.
  json j = Valid();
  j["covars"][1] = {{1e-300, 0.0}, {0.0, 1e-300}};
  EXPECT_EQ(Error(j).first, "covars[1]");
  EXPECT_THAT(Error(j).second, HasSubstr("variance 1e-300 of feature 0 is outside 1e-12 … 1e+12"));
  j = Valid();
  j["covars"][0] = {{1.0, 1.0 - 1e-15}, {1.0 - 1e-15, 1.0}};  // positive definite, but only just
  EXPECT_EQ(Error(j).first, "covars[0]");
  EXPECT_THAT(Error(j).second, HasSubstr("numerically singular"));
  j = Valid();
  j["means"][1][1] = 1e200;
  EXPECT_EQ(Error(j).first, "means[1][1]");
  j = DiagModel(2, 2);
  j["covars"][1][0] = 1e300;
  EXPECT_EQ(Error(j).first, "covars[1]");
}

TEST(HmmJsonTest, EmbeddedModelsReportTheirPath) {
  json j = Valid();
  j["transmat"][0] = {0.9, 0.2};
  try {
    HmmFromJson(j, "classifier.json", "models.pick");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "models.pick.transmat[0]");
    EXPECT_THAT(e.what(), HasSubstr("classifier.json"));
  }
}

TEST(HmmJsonTest, FilesAndSyntaxErrors) {
  // Per process: the test also runs under the generic kernel, possibly at the same time.
  const auto dir = std::filesystem::temp_directory_path() / ("intentscope_hmm_json_test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const GaussianHmm m = HmmFromJson(Valid(), "m.json");
  SaveHmm(dir / "m.json", m);
  EXPECT_EQ(LoadHmm(dir / "m.json").covars(), m.covars());
  std::ofstream(dir / "bad.json") << "{\n  \"n_components\": 2,\n  oops\n}";
  try {
    LoadHmm(dir / "bad.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_GT(e.column(), 0u);
  }
  EXPECT_THROW(LoadHmm(dir / "absent.json"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(HmmJsonTest, SequencesAreCheckedSampleBySample) {
  const auto seqs = SequencesFromJson(json::parse(R"({"sequences": [[[1, 2], [3, 4]], [[5, 6]]]})"), "d");
  ASSERT_EQ(seqs.size(), 2u);
  EXPECT_EQ(seqs[0](1, 0), 3.0);
  EXPECT_EQ(seqs[1].rows(), 1);
  auto field = [](const char* text) {
    try {
      SequencesFromJson(json::parse(text), "d.json");
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field(R"({"sequences": [[[1, 2], [3, 4]], [[5, 6, 7]]]})"), "sequences[1][0]");
  EXPECT_EQ(field(R"({"sequences": [[[1, 2]], []]})"), "sequences[1]");
  EXPECT_EQ(field(R"({"sequences": [[[1, null]]]})"), "sequences[0][0][1]");
  EXPECT_EQ(field(R"({"seqs": []})"), "sequences");
  EXPECT_EQ(field(R"({"sequences": []})"), "sequences");
}

}  // namespace
}  // namespace intentscope::hmm
