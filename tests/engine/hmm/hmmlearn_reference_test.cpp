// The engine's GaussianHmm against real hmmlearn 0.3.3 outputs kept in
// ../shared/reference/hmmlearn/ (README there: how they were produced and the
// tolerances used below).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/json_file.h"
#include "engine/hmm/gaussian_hmm.h"
#include "engine/hmm/hmm_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::hmm {
namespace {

using nlohmann::json;

constexpr const char* kScoreCases = "reference/hmmlearn/score_cases.json";
constexpr const char* kFitCases = "reference/hmmlearn/fit_cases.json";
constexpr double kScoreRel = 1e-10;
constexpr double kPosteriorAbs = 1e-9;
constexpr double kParamRel = 1e-8;
constexpr double kParamAbs = 1e-12;

json Load(const char* relative) { return ReadJsonFile(testing::SharedDir() / relative); }

Eigen::MatrixXd Matrix(const json& j) {
  Eigen::MatrixXd m(j.size(), j.at(0).size());
  for (std::size_t r = 0; r < j.size(); ++r)
    for (std::size_t c = 0; c < j[r].size(); ++c) m(r, c) = j[r][c].get<double>();
  return m;
}

Eigen::VectorXd Vector(const json& j) {
  Eigen::VectorXd v(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) v[i] = j[i].get<double>();
  return v;
}

void ExpectRel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

void ExpectParams(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  for (Eigen::Index r = 0; r < actual.rows(); ++r)
    for (Eigen::Index c = 0; c < actual.cols(); ++c)
      EXPECT_NEAR(actual(r, c), expected(r, c), std::max(kParamAbs, kParamRel * std::abs(expected(r, c))))
          << what << "(" << r << ", " << c << ")";
}

// Model parameters as hmmlearn stores them, in the case's own JSON layout.
GaussianHmm ModelFrom(const json& params, const std::string& covariance_type) {
  json j = params;
  j["n_components"] = params["startprob"].size();
  j["n_features"] = params["means"][0].size();
  j["covariance_type"] = covariance_type;
  return HmmFromJson(j, "reference");
}

void ExpectModel(const GaussianHmm& m, const json& expected, const std::string& what) {
  ExpectParams(m.startprob(), Vector(expected["startprob"]), what + " startprob");
  ExpectParams(m.transmat(), Matrix(expected["transmat"]), what + " transmat");
  ExpectParams(m.means(), Matrix(expected["means"]), what + " means");
  if (m.covariance_type() == CovarianceType::kFull) {
    for (int k = 0; k < m.n_components(); ++k)
      ExpectParams(m.covars()[k], Matrix(expected["covars"][k]), what + " covars[" + std::to_string(k) + "]");
  } else {
    ExpectParams(m.DiagonalCovars(), Matrix(expected["covars"]), what + " covars");
  }
}

class HmmlearnScoreTest : public ::testing::TestWithParam<Implementation> {};

TEST_P(HmmlearnScoreTest, ScoresPosteriorsEmissionsAndViterbiMatch) {
  INTENTSCOPE_REQUIRE_SHARED(kScoreCases);
  const json cases = Load(kScoreCases)["cases"];
  ASSERT_GE(cases.size(), 3u);
  for (const json& c : cases) {
    const std::string name = c["name"];
    const GaussianHmm model = HmmFromJson(c, kScoreCases, name);
    std::vector<Eigen::MatrixXd> all;
    for (const json& s : c["sequences"]) {
      const Eigen::MatrixXd X = Matrix(s["X"]);
      const std::string what = name + " T=" + std::to_string(X.rows());
      all.push_back(X);
      ExpectRel(model.Score(X), s["score"], kScoreRel, what + " score");
      const Posteriors p = model.ScoreSamples(X, GetParam());
      ExpectRel(p.log_likelihood, s["score"], kScoreRel, what + " ScoreSamples");
      const Eigen::MatrixXd expected = Matrix(s["posteriors"]);
      EXPECT_LE((p.posteriors - expected).cwiseAbs().maxCoeff(), kPosteriorAbs) << what;
      if (s.contains("log_emission")) {
        const Eigen::MatrixXd lb = Matrix(s["log_emission"]);
        const Eigen::MatrixXd ours = model.LogEmissions(X);
        for (Eigen::Index t = 0; t < lb.rows(); ++t)
          for (Eigen::Index k = 0; k < lb.cols(); ++k)
            ExpectRel(ours(t, k), lb(t, k), kScoreRel, what + " log_emission");
      }
      const ViterbiPath v = model.Decode(X);
      ExpectRel(v.log_prob, s["viterbi_logprob"], kScoreRel, what + " viterbi_logprob");
      EXPECT_EQ(v.states, s["viterbi_path"].get<std::vector<int>>()) << what;
    }
    // Stacked with lengths: the plain sum of per-sequence scores.
    const json& stacked = c["all_sequences_with_lengths"];
    const std::vector<Eigen::Index> lengths = stacked["lengths"].get<std::vector<Eigen::Index>>();
    Eigen::Index n = 0;
    for (const auto& X : all) n += X.rows();
    Eigen::MatrixXd X(n, model.n_features());
    n = 0;
    for (const auto& s : all) {
      X.middleRows(n, s.rows()) = s;
      n += s.rows();
    }
    ExpectRel(model.Score(X, lengths), stacked["score"], kScoreRel, name + " stacked score");
    ExpectRel(model.Score(all), stacked["score"], kScoreRel, name + " list score");
    ExpectRel(model.Decode(X, lengths).log_prob, stacked["viterbi_logprob"], kScoreRel, name + " stacked viterbi");
  }
}

INSTANTIATE_TEST_SUITE_P(BothImplementations, HmmlearnScoreTest,
                         ::testing::Values(Implementation::kScaling, Implementation::kLog));

struct FitCase {
  std::string covariance_type;
  Eigen::MatrixXd X;
  std::vector<Eigen::Index> lengths;
  json data;
};

FitCase LoadFitCase(const json& c) {
  return {c["covariance_type"], Matrix(c["X"]), c["lengths"].get<std::vector<Eigen::Index>>(), c};
}

struct FitParam {
  Implementation implementation;
  unsigned threads;
};

class HmmlearnFitTest : public ::testing::TestWithParam<FitParam> {};

TEST_P(HmmlearnFitTest, HistoryAndFittedParametersMatch) {
  INTENTSCOPE_REQUIRE_SHARED(kFitCases);
  const json cases = Load(kFitCases)["cases"];
  ASSERT_GE(cases.size(), 1u);
  for (const json& c : cases) {
    const FitCase fc = LoadFitCase(c);
    const std::string name = c["name"];
    GaussianHmm model = ModelFrom(c["init_params"], fc.covariance_type);
    FitOptions o;
    o.init_params = "";
    o.params = "stmc";
    o.n_iter = 10;
    o.tol = 0.0;
    o.implementation = GetParam().implementation;
    o.threads = GetParam().threads;
    const FitResult r = model.Fit(fc.X, fc.lengths, o);
    const std::vector<double> history = c["monitor_history"];
    ASSERT_EQ(r.history.size(), history.size()) << name;
    EXPECT_EQ(r.iterations, c["n_iter_run"].get<int>());
    for (std::size_t i = 0; i < history.size(); ++i)
      ExpectRel(r.history[i], history[i], kScoreRel, name + " history[" + std::to_string(i) + "]");
    ExpectModel(model, c["final"], name + " final");
    ExpectRel(model.Score(fc.X, fc.lengths), c["final_score"], kScoreRel, name + " final score");
    EXPECT_EQ(r.starved_states + r.regularized_covariances + r.skipped_sequences, 0);
  }
}

TEST_P(HmmlearnFitTest, FixedIterationVariantAndEveryIterationMatch) {
  INTENTSCOPE_REQUIRE_SHARED(kFitCases);
  // Named: a range-for over Load(…)["cases"] destroys Load's value before
  // the body runs (ASan: heap-use-after-free).
  const json cases = Load(kFitCases);
  for (const json& c : cases["cases"]) {
    const FitCase fc = LoadFitCase(c);
    const std::string name = c["name"];
    const json& v = c["fixed_iters_variant"];
    GaussianHmm model = ModelFrom(c["init_params"], fc.covariance_type);
    FitOptions o;
    o.init_params = "";
    o.n_iter = 10;
    o.tol = -std::numeric_limits<double>::infinity();
    o.implementation = GetParam().implementation;
    o.threads = GetParam().threads;
    const FitResult r = model.Fit(fc.X, fc.lengths, o);
    EXPECT_EQ(r.iterations, v["n_iter_run"].get<int>());
    EXPECT_FALSE(r.converged);  // tol = −inf: the cap stopped it
    const std::vector<double> history = v["monitor_history"];
    ASSERT_EQ(r.history.size(), history.size());
    for (std::size_t i = 0; i < history.size(); ++i)
      ExpectRel(r.history[i], history[i], kScoreRel, name + " fixed history");
    ExpectModel(model, v["final"], name + " fixed final");
    ExpectRel(model.Score(fc.X, fc.lengths), v["final_score"], kScoreRel, name + " fixed score");

    const json& steps = c["params_after_iter"];
    for (std::size_t i = 0; i < steps.size(); ++i) {
      GaussianHmm stepwise = ModelFrom(c["init_params"], fc.covariance_type);
      o.n_iter = static_cast<int>(i + 1);
      stepwise.Fit(fc.X, fc.lengths, o);
      ExpectModel(stepwise, steps[i], name + " after iteration " + std::to_string(i + 1));
    }
  }
}

TEST_P(HmmlearnFitTest, FirstEStepStatisticsMatch) {
  INTENTSCOPE_REQUIRE_SHARED(kFitCases);
  // Named: a range-for over Load(…)["cases"] destroys Load's value before
  // the body runs (ASan: heap-use-after-free).
  const json cases = Load(kFitCases);
  for (const json& c : cases["cases"]) {
    const FitCase fc = LoadFitCase(c);
    const GaussianHmm model = ModelFrom(c["init_params"], fc.covariance_type);
    std::vector<Eigen::MatrixXd> seqs;
    Eigen::Index row = 0;
    for (Eigen::Index len : fc.lengths) {
      seqs.push_back(fc.X.middleRows(row, len));
      row += len;
    }
    const SufficientStatistics s = model.ComputeStatistics(seqs, GetParam().implementation, GetParam().threads);
    const json& e = c["first_estep_stats"];
    ExpectRel(s.log_likelihood, c["first_estep_logprob"], kScoreRel, "first E-step log-likelihood");
    EXPECT_EQ(s.n_sequences, e["nobs"].get<int>());
    ExpectParams(s.start, Vector(e["start"]), "start");
    ExpectParams(s.trans, Matrix(e["trans"]), "trans");
    ExpectParams(s.post, Vector(e["post"]), "post");
    ExpectParams(s.obs, Matrix(e["obs"]), "obs");
    if (model.covariance_type() == CovarianceType::kFull)
      for (int k = 0; k < model.n_components(); ++k)
        ExpectParams(s.obs_obs_t[k], Matrix(e["obs*obs.T"][k]), "obs*obs.T");
  }
}

INSTANTIATE_TEST_SUITE_P(ImplementationsAndThreads, HmmlearnFitTest,
                         ::testing::Values(FitParam{Implementation::kScaling, 1}, FitParam{Implementation::kScaling, 2},
                                           FitParam{Implementation::kLog, 2}));

}  // namespace
}  // namespace intentscope::hmm
