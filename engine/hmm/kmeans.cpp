#include "engine/hmm/kmeans.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <span>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"
#include "engine/hmm/avx2_kernels.h"
#include "engine/hmm/kernel_dispatch.h"

namespace intentscope::hmm {
namespace {

using Eigen::Index;

// Uniform in [0, 1) from 53 random bits, independent of the standard library.
double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Index n with probability weight(n) / Σ weight (inverse CDF).
Index Draw(const Eigen::VectorXd& cumulative, std::mt19937_64& rng) {
  const double total = cumulative[cumulative.size() - 1];
  const double u = Uniform(rng) * total;
  const double* begin = cumulative.data();
  const double* it = std::upper_bound(begin, begin + cumulative.size(), u);
  return std::min<Index>(it - begin, cumulative.size() - 1);
}

// The points twice: XT (D × n, one point per column) for the generic loops,
// and X (n × D, column j at x + j·ld) for the AVX2 kernels (k = 4 only).
struct Points {
  const Eigen::MatrixXd& XT;
  const double* x;
  Index ld;
  bool simd;  // ActiveKernel() is AVX2 + FMA (kernel_dispatch.h: agrees to rounding)
};

// Squared distances of every point to the points `from[q]`, capped at `cap`,
// into out[q] (q < m ≤ avx2::kMaxCandidates).
void DistancesTo(const Points& points, const Index* from, int m, const Eigen::VectorXd* cap, Eigen::VectorXd* out) {
  const Eigen::MatrixXd& XT = points.XT;
  const Index n = XT.cols(), D = XT.rows();
  if (points.simd) {
    const double* c[avx2::kMaxCandidates];
    double* o[avx2::kMaxCandidates];
    for (int q = 0; q < m; ++q) {
      c[q] = XT.col(from[q]).data();
      o[q] = out[q].data();
    }
    avx2::SquaredDistances(points.x, points.ld, n, static_cast<int>(D), c, m, cap ? cap->data() : nullptr, o);
    return;
  }
  for (int q = 0; q < m; ++q) {
    const double* c = XT.col(from[q]).data();
    for (Index p = 0; p < n; ++p) {
      const double* x = XT.col(p).data();
      double d = 0.0;
      for (Index j = 0; j < D; ++j) d += (x[j] - c[j]) * (x[j] - c[j]);
      out[q][p] = cap ? std::min(d, (*cap)[p]) : d;
    }
  }
}

Eigen::MatrixXd SeedPlusPlus(const Points& points, int k, std::mt19937_64& rng) {
  const Eigen::MatrixXd& XT = points.XT;
  const Index n = XT.cols();
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(k)));
  Eigen::MatrixXd centers(k, XT.rows());
  const Index first = std::min<Index>(static_cast<Index>(Uniform(rng) * static_cast<double>(n)), n - 1);
  centers.row(0) = XT.col(first).transpose();
  Eigen::VectorXd closest(n), cumulative(n);
  std::vector<Eigen::VectorXd> candidate_d(static_cast<std::size_t>(trials), Eigen::VectorXd(n));
  std::vector<Index> cands(static_cast<std::size_t>(trials));
  DistancesTo(points, &first, 1, nullptr, &closest);
  for (int c = 1; c < k; ++c) {
    std::partial_sum(closest.data(), closest.data() + n, cumulative.data());
    // Every draw of a step reads the same cumulative sums, so the candidates
    // are drawn first and share one pass over the points.
    for (int trial = 0; trial < trials; ++trial)  // all points on chosen centres: any point will do
      cands[trial] = cumulative[n - 1] > 0.0 ? Draw(cumulative, rng) : static_cast<Index>(trial % n);
    for (int q = 0; q < trials; q += avx2::kMaxCandidates)
      DistancesTo(points, cands.data() + q, std::min(avx2::kMaxCandidates, trials - q), &closest,
                  candidate_d.data() + q);
    double best_pot = std::numeric_limits<double>::infinity();
    int best = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const double pot = candidate_d[trial].sum();
      if (pot < best_pot) {
        best_pot = pot;
        best = trial;
      }
    }
    centers.row(c) = XT.col(cands[best]).transpose();
    closest.swap(candidate_d[best]);
  }
  return centers;
}

// Squared distance from point p (column of XT) to each centre; returns the
// nearest centre (lowest index on ties) and its distance. `C` is the k × D
// centre matrix (column-major), so the k centres' j-th coordinates are
// contiguous: for K = 4 the loop runs across centres in SIMD lanes, summing
// each centre's terms in the same order (j ascending) as a scalar loop, so
// the result is bit-identical to the generic path.
template <int K>
Index NearestFixed(const Eigen::MatrixXd& XT, Index p, const Eigen::MatrixXd& C, double& distance) {
  const Index D = XT.rows();
  const double* x = XT.col(p).data();
  const double* c = C.data();
  double d[K] = {};
  for (Index j = 0; j < D; ++j) {
    const double xj = x[j];
    for (int k = 0; k < K; ++k) {
      const double diff = c[j * K + k] - xj;
      d[k] += diff * diff;
    }
  }
  Index best = 0;
  distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < K; ++k) {
    if (d[k] < distance) {
      distance = d[k];
      best = k;
    }
  }
  return best;
}

Index Nearest(const Eigen::MatrixXd& XT, Index p, const Eigen::MatrixXd& C, double& distance) {
  const Index D = XT.rows(), k = C.rows();
  if (k == 4) return NearestFixed<4>(XT, p, C, distance);
  const double* x = XT.col(p).data();
  Index best = 0;
  distance = std::numeric_limits<double>::infinity();
  for (Index c = 0; c < k; ++c) {
    double d = 0.0;
    for (Index j = 0; j < D; ++j) d += (C(c, j) - x[j]) * (C(c, j) - x[j]);
    if (d < distance) {
      distance = d;
      best = c;
    }
  }
  return best;
}

// The centres' update of a Lloyd iteration: each cluster's mean, an empty
// cluster moved to the point farthest from its centre (whose distance then
// counts as 0). Returns the squared shift; CT (D × k) is updated.
double MoveCentres(const Eigen::MatrixXd& XT, const Eigen::MatrixXd& sums, const Eigen::VectorXd& counts,
                   Eigen::VectorXd& dist, Eigen::MatrixXd& CT) {
  Eigen::MatrixXd next = CT;
  for (Index c = 0; c < CT.cols(); ++c) {
    if (counts[c] > 0.0) {
      next.col(c) = sums.col(c) / counts[c];
    } else {
      Index far;
      dist.maxCoeff(&far);
      next.col(c) = XT.col(far);
      dist[far] = 0.0;
    }
  }
  const double shift = (next - CT).squaredNorm();
  CT = std::move(next);
  return shift;
}

void Finish(const Eigen::MatrixXd& XT, const Eigen::MatrixXd& CT, KMeansResult& r) {
  r.inertia = 0.0;
  for (Index p = 0; p < XT.cols(); ++p) r.inertia += (XT.col(p) - CT.col(r.labels[p])).squaredNorm();
  r.centers = CT.transpose();
}

// Lloyd iterations from `centers` (the generic kernels); returns the result
// of this restart. Works
// on transposed copies (one point, one centre per contiguous column): the
// per-point loops over a column-major N × D matrix were strided and cost
// most of an HMM fit's initialisation.
KMeansResult Lloyd(const Points& points, const Eigen::MatrixXd& centers, int max_iter, double shift_tol) {
  const Eigen::MatrixXd& XT = points.XT;
  const Index n = XT.cols(), D = XT.rows();
  const Index k = centers.rows();
  KMeansResult r;
  r.labels = Eigen::VectorXi::Constant(n, -1);
  Eigen::MatrixXd CT = centers.transpose();
  Eigen::MatrixXd C = centers;  // k × D: what Nearest reads
  Eigen::VectorXd dist(n);
  for (int it = 1; it <= max_iter; ++it) {
    bool changed = false;
    for (Index p = 0; p < n; ++p) {
      const Index best = Nearest(XT, p, C, dist[p]);
      if (r.labels[p] != best) changed = true;
      r.labels[p] = static_cast<int>(best);
    }
    r.iterations = it;
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(D, k);
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Index p = 0; p < n; ++p) {  // raw pointers: a dynamic-size column add per point costs more than its sum
      double* sum = sums.data() + static_cast<Index>(r.labels[p]) * D;
      const double* x = XT.data() + p * D;
      for (Index j = 0; j < D; ++j) sum[j] += x[j];
      counts[r.labels[p]] += 1.0;
    }
    const double shift = MoveCentres(XT, sums, counts, dist, CT);
    C = CT.transpose();
    if (shift <= shift_tol) {
      double unused;
      for (Index p = 0; p < n; ++p) r.labels[p] = static_cast<int>(Nearest(XT, p, C, unused));
      break;
    }
  }
  Finish(XT, CT, r);
  return r;
}

// Lloyd for several restarts with k = 4 on the AVX2 kernels, in lockstep:
// each iteration assigns the points chunk by chunk for every running restart
// (a chunk stays in cache across restarts; alone, each pass would stream the
// points from memory) and sums all restarts' clusters in one pass. Each
// restart computes exactly what Lloyd computes for it. Labels are kept as
// bytes and the distances formed only when a cluster empties (MoveCentres
// needs them then): 2 bytes of traffic per point and restart, not 24.
std::vector<KMeansResult> LloydRuns(const Points& points, std::span<const Eigen::MatrixXd> seeds, int max_iter,
                                    double shift_tol) {
  constexpr Index kChunk = 512;
  constexpr unsigned char kUnassigned = 0xFF;
  const Eigen::MatrixXd& XT = points.XT;
  const Index n = XT.cols(), D = XT.rows();
  const std::size_t runs = seeds.size();
  struct Run {
    std::vector<unsigned char> labels;
    int iterations = 0;
    Eigen::MatrixXd CT, C;
    Eigen::MatrixXd sums;
    Eigen::VectorXd counts;
    bool running = true;
  };
  std::vector<Run> state(runs);
  for (std::size_t i = 0; i < runs; ++i) {
    state[i].labels.assign(static_cast<std::size_t>(n), kUnassigned);
    state[i].C = seeds[i];
    state[i].CT = seeds[i].transpose();
    state[i].sums = Eigen::MatrixXd::Zero(D, 4);
    state[i].counts = Eigen::VectorXd::Zero(4);
  }
  const auto assign = [&](const std::vector<Run*>& which, std::vector<char>& changed) {
    changed.assign(which.size(), 0);
    for (Index p0 = 0; p0 < n; p0 += kChunk) {
      const Index len = std::min(kChunk, n - p0);
      for (std::size_t w = 0; w < which.size(); ++w)
        changed[w] |= avx2::NearestOf4(points.x + p0, points.ld, len, static_cast<int>(D), which[w]->C.data(),
                                       which[w]->labels.data() + p0, nullptr);
    }
  };
  std::vector<char> changed;
  Eigen::VectorXd dist;
  for (int it = 1; it <= max_iter; ++it) {
    std::vector<Run*> running;
    for (Run& s : state)
      if (s.running) running.push_back(&s);
    if (running.empty()) break;
    assign(running, changed);
    std::vector<Run*> moving;
    for (std::size_t w = 0; w < running.size(); ++w) {
      running[w]->iterations = it;
      if (changed[w]) {
        moving.push_back(running[w]);
      } else {
        running[w]->running = false;
      }
    }
    for (std::size_t b = 0; b < moving.size(); b += avx2::kMaxRuns) {
      const int m = static_cast<int>(std::min<std::size_t>(avx2::kMaxRuns, moving.size() - b));
      const unsigned char* labels[avx2::kMaxRuns];
      double* sums[avx2::kMaxRuns];
      double* counts[avx2::kMaxRuns];
      for (int q = 0; q < m; ++q) {
        labels[q] = moving[b + q]->labels.data();
        sums[q] = moving[b + q]->sums.data();
        counts[q] = moving[b + q]->counts.data();
      }
      avx2::ClusterSums4Runs(XT.data(), n, static_cast<int>(D), m, labels, sums, counts);
    }
    std::vector<Run*> converged;
    for (Run* s : moving) {
      if (s->counts.minCoeff() == 0.0) {  // the distances of this assignment (same labels again)
        dist.resize(n);
        avx2::NearestOf4(points.x, points.ld, n, static_cast<int>(D), s->C.data(), s->labels.data(), dist.data());
      }
      const double shift = MoveCentres(XT, s->sums, s->counts, dist, s->CT);
      s->C = s->CT.transpose();
      if (shift <= shift_tol) converged.push_back(s);
    }
    if (!converged.empty()) assign(converged, changed);  // the final labels of a converged restart
    for (Run* s : converged) s->running = false;
  }
  std::vector<KMeansResult> out(runs);
  for (std::size_t i = 0; i < runs; ++i) {
    KMeansResult& r = out[i];
    r.iterations = state[i].iterations;
    r.labels = Eigen::Map<const Eigen::Matrix<unsigned char, Eigen::Dynamic, 1>>(state[i].labels.data(), n).cast<int>();
    Finish(XT, state[i].CT, r);
  }
  return out;
}

}  // namespace

KMeansResult KMeans(const Eigen::Ref<const Eigen::MatrixXd>& X, int k, std::uint64_t seed, int n_init, int max_iter,
                    double tol, unsigned threads) {
  if (k < 1) throw std::invalid_argument(fmt::format("KMeans: k must be >= 1, got {}", k));
  if (X.rows() < k) throw std::invalid_argument(fmt::format("KMeans: {} points cannot form {} clusters", X.rows(), k));
  if (n_init < 1) throw std::invalid_argument("KMeans: n_init must be >= 1");
  if (!X.allFinite()) throw std::invalid_argument("KMeans: data has non-finite entries");
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const double mean_var = (X.rowwise() - mean).colwise().squaredNorm().mean() / static_cast<double>(X.rows());
  const Eigen::MatrixXd XT = X.transpose();
  const Points points{XT, X.data(), X.outerStride(),
                      ActiveKernel() == Kernel::kAvx2Fma && X.cols() <= avx2::kMaxFeatures};
  std::mt19937_64 rng(seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  // Seeds in order from the one RNG, then the restarts' Lloyd iterations in
  // parallel: the result does not depend on the thread count.
  std::vector<Eigen::MatrixXd> seeds;
  for (int run = 0; run < n_init; ++run) seeds.push_back(SeedPlusPlus(points, k, rng));
  std::vector<KMeansResult> runs(static_cast<std::size_t>(n_init));
  if (points.simd && k == 4) {
    // Restarts in lockstep, one group per thread (LloydRuns).
    const std::size_t groups = std::min<std::size_t>(runs.size(), threads == 0 ? DefaultThreadCount() : threads);
    ParallelFor(groups, threads, [&](std::size_t g, unsigned) {
      const std::size_t begin = g * runs.size() / groups, end = (g + 1) * runs.size() / groups;
      std::vector<KMeansResult> part =
          LloydRuns(points, std::span(seeds).subspan(begin, end - begin), max_iter, tol * mean_var);
      for (std::size_t i = begin; i < end; ++i) runs[i] = std::move(part[i - begin]);
    });
  } else {
    ParallelFor(runs.size(), threads,
                [&](std::size_t run, unsigned) { runs[run] = Lloyd(points, seeds[run], max_iter, tol * mean_var); });
  }
  for (KMeansResult& r : runs)
    if (r.inertia < best.inertia) best = std::move(r);
  return best;
}

}  // namespace intentscope::hmm
