// intentscope-cli hmm score|fit: the Gaussian HMM (engine/hmm, docs/HMM.md)
// on JSON files, for checking the engine against hmmlearn by hand.
//
//   hmm score --model M.json --data D.json [--posteriors]
//     prints {"scores": [per sequence], "total": sum, "viterbi_logprob": [...],
//             "viterbi_paths": [[...]], "posteriors": [[[...]]] (with --posteriors)}
//   hmm fit --init M0.json --data D.json [--n-iter N] [--tol T] --out M.json
//     starts from M0 as given (no re-initialisation), writes M.json and prints
//     {"history": [...], "iterations": n, "converged": bool}
// D.json is {"sequences": [[[x_0..x_{D-1}], ...], ...]}. A log-likelihood
// that is not a finite double (a sample so far from every state that its
// density underflows to 0) is an error naming the sequence and sample: JSON
// has no infinities, and a null score would read as a result.

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "engine/common/input_error.h"
#include "engine/hmm/gaussian_hmm.h"
#include "engine/hmm/hmm_json.h"

namespace intentscope::cli {
namespace {

using nlohmann::json;

std::vector<Eigen::MatrixXd> LoadData(const std::string& path, const hmm::GaussianHmm& model) {
  std::vector<Eigen::MatrixXd> seqs = hmm::LoadSequences(path);
  for (std::size_t i = 0; i < seqs.size(); ++i)
    if (seqs[i].cols() != model.n_features())
      throw InputError(path, 0, 0, fmt::format("sequences[{}][0]", i),
                       fmt::format("expected {} features per sample (the model's n_features), got {}",
                                   model.n_features(), seqs[i].cols()));
  return seqs;
}

// A sequence whose log-likelihood is not finite: the first sample that no
// state can explain (every log-density −inf) is what to look at.
[[noreturn]] void ReportUnscorable(const std::string& path, std::size_t sequence, const hmm::GaussianHmm& model,
                                   const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd log_b = model.LogEmissions(X);
  for (Eigen::Index t = 0; t < log_b.rows(); ++t) {
    if (!std::isfinite(log_b.row(t).maxCoeff()))
      throw InputError(path, 0, 0, fmt::format("sequences[{}][{}]", sequence, t),
                       "this sample lies so far from every state of the model that its density is 0 in double "
                       "precision: the log-likelihood is not a finite number");
  }
  throw InputError(path, 0, 0, fmt::format("sequences[{}]", sequence),
                   "the log-likelihood of this sequence is not a finite number in double precision");
}

struct ScoreArgs {
  std::string model, data;
  bool posteriors = false;
};

struct FitArgs {
  std::string init, data, out;
  int n_iter = 10;
  double tol = 1e-2;
};

void RunScore(const ScoreArgs& a) {
  const hmm::GaussianHmm model = hmm::LoadHmm(a.model);
  const std::vector<Eigen::MatrixXd> seqs = LoadData(a.data, model);
  json scores = json::array(), logprobs = json::array(), paths = json::array(), posteriors = json::array();
  double total = 0.0;
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    const Eigen::MatrixXd& X = seqs[i];
    const double score = model.Score(X);
    const hmm::ViterbiPath v = model.Decode(X);
    if (!std::isfinite(score) || !std::isfinite(v.log_prob)) ReportUnscorable(a.data, i, model, X);
    total += score;
    scores.push_back(score);
    logprobs.push_back(v.log_prob);
    paths.push_back(v.states);
    if (a.posteriors) {
      const Eigen::MatrixXd g = model.ScoreSamples(X).posteriors;
      json rows = json::array();
      for (Eigen::Index t = 0; t < g.rows(); ++t) {
        json row = json::array();
        for (Eigen::Index k = 0; k < g.cols(); ++k) row.push_back(g(t, k));
        rows.push_back(std::move(row));
      }
      posteriors.push_back(std::move(rows));
    }
  }
  json out = {{"scores", scores}, {"total", total}, {"viterbi_logprob", logprobs}, {"viterbi_paths", paths}};
  if (a.posteriors) out["posteriors"] = posteriors;
  std::cout << out.dump() << "\n";
}

void RunFit(const FitArgs& a) {
  hmm::GaussianHmm model = hmm::LoadHmm(a.init);
  const std::vector<Eigen::MatrixXd> seqs = LoadData(a.data, model);
  hmm::FitOptions o;
  o.init_params = "";
  o.n_iter = a.n_iter;
  o.tol = a.tol;
  const hmm::FitResult r = model.Fit(seqs, o);
  hmm::SaveHmm(a.out, model);
  std::cout << json{{"history", r.history}, {"iterations", r.iterations}, {"converged", r.converged}}.dump() << "\n";
}

}  // namespace

void AddHmmCommand(CLI::App& app) {
  CLI::App* hmm = app.add_subcommand("hmm", "Gaussian HMM: score sequences or fit a model (hmmlearn semantics)");
  hmm->require_subcommand(1);

  auto score = std::make_shared<ScoreArgs>();
  CLI::App* s = hmm->add_subcommand("score", "Log-likelihoods, Viterbi paths and posteriors of sequences");
  s->add_option("--model", score->model, "Model JSON (docs/HMM.md)")->required();
  s->add_option("--data", score->data, "Sequences JSON {\"sequences\": [[[...], ...], ...]}")->required();
  s->add_flag("--posteriors", score->posteriors, "Also print the state posteriors");
  s->callback([score] { RunScore(*score); });

  auto fit = std::make_shared<FitArgs>();
  CLI::App* f = hmm->add_subcommand("fit", "Baum-Welch from the given initial model (no re-initialisation)");
  f->add_option("--init", fit->init, "Initial model JSON")->required();
  f->add_option("--data", fit->data, "Training sequences JSON")->required();
  // The defaults are hmmlearn's GaussianHMM(n_iter=10, tol=1e-2), which this command is checked against.
  f->add_option("--n-iter", fit->n_iter, "Maximum EM iterations")->check(CLI::NonNegativeNumber);
  f->add_option("--tol", fit->tol,
                "Stop when an iteration gains less log-likelihood than this (-inf: never; "
                "write --tol=-inf)");
  f->add_option("--out", fit->out, "Where to write the fitted model JSON")->required();
  f->callback([fit] { RunFit(*fit); });
}

}  // namespace intentscope::cli
