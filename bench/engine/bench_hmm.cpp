// Gaussian HMM on the workload the peers were timed on (issue 6,
// docs/PERFORMANCE.md "Gaussian HMM"): a seeded generating model with 4
// states, 8 features, full covariances (means 1.5·N(0,1), random SPD
// covariances with eigenvalues uniform in [0.1, 2], self-transition 0.9),
// 1440 sequences with lengths uniform in [60, 300] (≈262k samples).
//   BM_EmIteration/threads: 20 EM iterations from fixed initial parameters
//     (tol = −inf); the counter is seconds per EM iteration.
//   BM_WindowScore: Score of 1440 windows of 54 samples (the first 54 of
//     each sequence, each a contiguous matrix), one core; counter = s per window.
//   BM_Posteriors: ScoreSamples (forward-backward posteriors) of all 1440
//     sequences under the generating model, one core; counter = s per sample.
//   BM_KMeans: the k-means++ initialisation of a fit on the same ≈262k
//     samples (k = 4, 10 restarts, one thread; the samples come in the
//     generating model's state runs, as a time series' do).
//   The *Generic variants run the same on the baseline SSE2 kernels; the
//   others on the CPU's best (AVX2 + FMA where available, kernel_dispatch.h).
// Run: bench_hmm --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <random>
#include <vector>

#include <Eigen/QR>
#include <benchmark/benchmark.h>

#include "engine/hmm/gaussian_hmm.h"
#include "engine/hmm/kernel_dispatch.h"
#include "engine/hmm/kmeans.h"

namespace intentscope::hmm {
namespace {

constexpr int kStates = 4, kFeatures = 8, kSequences = 1440, kWindow = 54, kEmIterations = 20;

struct Workload {
  GaussianHmm truth{kStates, kFeatures};
  GaussianHmm initial{kStates, kFeatures};
  Eigen::MatrixXd stacked;  // N × D, sequences one after the other
  std::vector<Eigen::Index> lengths;
};

const Workload& GetWorkload() {
  static const Workload workload = [] {
    Workload w;
    std::mt19937_64 rng(20261214);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> eigen(0.1, 2.0);
    Eigen::MatrixXd means(kStates, kFeatures);
    for (Eigen::Index i = 0; i < means.size(); ++i) means(i) = 1.5 * normal(rng);
    std::vector<Eigen::MatrixXd> covars;
    for (int k = 0; k < kStates; ++k) {
      Eigen::MatrixXd a(kFeatures, kFeatures);
      for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = normal(rng);
      const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ();
      Eigen::VectorXd ev(kFeatures);
      for (int i = 0; i < kFeatures; ++i) ev[i] = eigen(rng);
      const Eigen::MatrixXd c = q * ev.asDiagonal() * q.transpose();
      covars.push_back(0.5 * (c + c.transpose()));
    }
    Eigen::MatrixXd transmat = Eigen::MatrixXd::Constant(kStates, kStates, 0.1 / (kStates - 1));
    transmat.diagonal().setConstant(0.9);
    w.truth.SetTransmat(transmat);
    w.truth.SetMeans(means);
    w.truth.SetCovars(covars);

    std::uniform_int_distribution<int> length(60, 300);
    std::vector<Eigen::MatrixXd> seqs;
    Eigen::Index n = 0;
    for (int s = 0; s < kSequences; ++s) {
      seqs.push_back(w.truth.Sample(length(rng), 1000 + s).X);
      w.lengths.push_back(seqs.back().rows());
      n += seqs.back().rows();
    }
    w.stacked.resize(n, kFeatures);
    n = 0;
    for (const Eigen::MatrixXd& s : seqs) {
      w.stacked.middleRows(n, s.rows()) = s;
      n += s.rows();
    }
    // Fixed initial parameters: perturbed means, unit covariances, a sticky
    // uniform-off-diagonal transmat, uniform startprob.
    Eigen::MatrixXd init_means = means;
    for (Eigen::Index i = 0; i < init_means.size(); ++i) init_means(i) += 0.5 * normal(rng);
    Eigen::MatrixXd init_trans = Eigen::MatrixXd::Constant(kStates, kStates, 0.1);
    init_trans.diagonal().setConstant(0.7);
    w.initial.SetMeans(init_means);
    w.initial.SetTransmat(init_trans);
    return w;
  }();
  return workload;
}

// Switches to the generic kernels for one benchmark run.
class GenericKernels {
 public:
  GenericKernels() : previous_(ActiveKernel()) { SelectKernel(Kernel::kGeneric); }
  ~GenericKernels() { SelectKernel(previous_); }
  GenericKernels(const GenericKernels&) = delete;
  GenericKernels& operator=(const GenericKernels&) = delete;

 private:
  Kernel previous_;
};

void BM_EmIteration(benchmark::State& state) {
  const Workload& w = GetWorkload();
  FitOptions o;
  o.init_params = "";
  o.n_iter = kEmIterations;
  o.tol = -std::numeric_limits<double>::infinity();
  o.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    GaussianHmm m = w.initial;
    const FitResult r = m.Fit(w.stacked, w.lengths, o);
    benchmark::DoNotOptimize(r.log_likelihood);
  }
  state.counters["s_per_em_iteration"] = benchmark::Counter(static_cast<double>(state.iterations() * kEmIterations),
                                                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["samples"] = static_cast<double>(w.stacked.rows());
}
BENCHMARK(BM_EmIteration)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EmIterationGeneric(benchmark::State& state) {
  const GenericKernels generic;
  BM_EmIteration(state);
}
BENCHMARK(BM_EmIterationGeneric)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WindowScore(benchmark::State& state) {
  const Workload& w = GetWorkload();
  // Each window is its own contiguous 54 × 8 matrix, as the classifier builds it.
  std::vector<Eigen::MatrixXd> windows;
  for (Eigen::Index s = 0, row = 0; s < kSequences; row += w.lengths[s], ++s)
    windows.push_back(w.stacked.middleRows(row, kWindow));
  for (auto _ : state) {
    double total = 0.0;
    for (const Eigen::MatrixXd& X : windows) total += w.truth.Score(X);
    benchmark::DoNotOptimize(total);
  }
  state.counters["s_per_window"] = benchmark::Counter(static_cast<double>(state.iterations() * kSequences),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WindowScore)->Unit(benchmark::kMillisecond);

void BM_WindowScoreGeneric(benchmark::State& state) {
  const GenericKernels generic;
  BM_WindowScore(state);
}
BENCHMARK(BM_WindowScoreGeneric)->Unit(benchmark::kMillisecond);

void BM_Posteriors(benchmark::State& state) {
  const Workload& w = GetWorkload();
  for (auto _ : state) benchmark::DoNotOptimize(w.truth.ScoreSamples(w.stacked, w.lengths).log_likelihood);
  state.counters["s_per_sample"] = benchmark::Counter(static_cast<double>(state.iterations() * w.stacked.rows()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Posteriors)->Unit(benchmark::kMillisecond);

void BM_PosteriorsGeneric(benchmark::State& state) {
  const GenericKernels generic;
  BM_Posteriors(state);
}
BENCHMARK(BM_PosteriorsGeneric)->Unit(benchmark::kMillisecond);

// For comparison: the same E-step work in hmmlearn's log-space recursion.
void BM_EmIterationLogSpace(benchmark::State& state) {
  const Workload& w = GetWorkload();
  FitOptions o;
  o.init_params = "";
  o.n_iter = 2;
  o.tol = -std::numeric_limits<double>::infinity();
  o.threads = 1;
  o.implementation = Implementation::kLog;
  for (auto _ : state) {
    GaussianHmm m = w.initial;
    benchmark::DoNotOptimize(m.Fit(w.stacked, w.lengths, o).log_likelihood);
  }
  state.counters["s_per_em_iteration"] = benchmark::Counter(static_cast<double>(state.iterations() * 2),
                                                            benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EmIterationLogSpace)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KMeans(benchmark::State& state) {
  const Workload& w = GetWorkload();
  for (auto _ : state) benchmark::DoNotOptimize(KMeans(w.stacked, kStates, 2022, 10, 300, 1e-4, 1).inertia);
  state.counters["samples"] = static_cast<double>(w.stacked.rows());
}
BENCHMARK(BM_KMeans)->Unit(benchmark::kMillisecond);

void BM_KMeansGeneric(benchmark::State& state) {
  const GenericKernels generic;
  BM_KMeans(state);
}
BENCHMARK(BM_KMeansGeneric)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace intentscope::hmm
