#include "engine/hmm/kmeans.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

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

Eigen::MatrixXd SeedPlusPlus(const Eigen::Ref<const Eigen::MatrixXd>& X, int k,
                             std::mt19937_64& rng) {
  const Index n = X.rows();
  const int trials = 2 + static_cast<int>(std::log(static_cast<double>(k)));
  Eigen::MatrixXd centers(k, X.cols());
  const Index first = std::min<Index>(static_cast<Index>(Uniform(rng) * static_cast<double>(n)), n - 1);
  centers.row(0) = X.row(first);
  Eigen::VectorXd closest = (X.rowwise() - centers.row(0)).rowwise().squaredNorm();
  Eigen::VectorXd cumulative(n), candidate_d(n), best_d(n);
  for (int c = 1; c < k; ++c) {
    std::partial_sum(closest.data(), closest.data() + n, cumulative.data());
    double best_pot = std::numeric_limits<double>::infinity();
    Index best = 0;
    for (int trial = 0; trial < trials; ++trial) {
      // All points coincide with chosen centres: any point will do.
      const Index cand = cumulative[n - 1] > 0.0 ? Draw(cumulative, rng) : static_cast<Index>(trial % n);
      candidate_d = (X.rowwise() - X.row(cand)).rowwise().squaredNorm().cwiseMin(closest);
      const double pot = candidate_d.sum();
      if (pot < best_pot) {
        best_pot = pot;
        best = cand;
        best_d = candidate_d;
      }
    }
    centers.row(c) = X.row(best);
    closest = best_d;
  }
  return centers;
}

// Lloyd iterations from `centers`; returns the result of this restart.
KMeansResult Lloyd(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd centers,
                   int max_iter, double shift_tol) {
  const Index n = X.rows();
  const Index k = centers.rows();
  KMeansResult r;
  r.labels = Eigen::VectorXi::Constant(n, -1);
  Eigen::VectorXd dist(n);
  for (int it = 1; it <= max_iter; ++it) {
    bool changed = false;
    for (Index p = 0; p < n; ++p) {
      Index best;
      dist[p] = (centers.rowwise() - X.row(p)).rowwise().squaredNorm().minCoeff(&best);
      if (r.labels[p] != best) changed = true;
      r.labels[p] = static_cast<int>(best);
    }
    r.iterations = it;
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, X.cols());
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Index p = 0; p < n; ++p) {
      sums.row(r.labels[p]) += X.row(p);
      counts[r.labels[p]] += 1.0;
    }
    Eigen::MatrixXd next = centers;
    for (Index c = 0; c < k; ++c) {
      if (counts[c] > 0.0) {
        next.row(c) = sums.row(c) / counts[c];
      } else {
        Index far;
        dist.maxCoeff(&far);
        next.row(c) = X.row(far);
        dist[far] = 0.0;
      }
    }
    const double shift = (next - centers).squaredNorm();
    centers = std::move(next);
    if (shift <= shift_tol) {
      for (Index p = 0; p < n; ++p) {
        Index best;
        (centers.rowwise() - X.row(p)).rowwise().squaredNorm().minCoeff(&best);
        r.labels[p] = static_cast<int>(best);
      }
      break;
    }
  }
  r.inertia = 0.0;
  for (Index p = 0; p < n; ++p) r.inertia += (X.row(p) - centers.row(r.labels[p])).squaredNorm();
  r.centers = std::move(centers);
  return r;
}

}  // namespace

KMeansResult KMeans(const Eigen::Ref<const Eigen::MatrixXd>& X, int k, std::uint64_t seed,
                    int n_init, int max_iter, double tol) {
  if (k < 1) throw std::invalid_argument(fmt::format("KMeans: k must be >= 1, got {}", k));
  if (X.rows() < k)
    throw std::invalid_argument(
        fmt::format("KMeans: {} points cannot form {} clusters", X.rows(), k));
  if (n_init < 1) throw std::invalid_argument("KMeans: n_init must be >= 1");
  if (!X.allFinite()) throw std::invalid_argument("KMeans: data has non-finite entries");
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const double mean_var = (X.rowwise() - mean).colwise().squaredNorm().mean() /
                          static_cast<double>(X.rows());
  std::mt19937_64 rng(seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int run = 0; run < n_init; ++run) {
    KMeansResult r = Lloyd(X, SeedPlusPlus(X, k, rng), max_iter, tol * mean_var);
    if (r.inertia < best.inertia) best = std::move(r);
  }
  return best;
}

}  // namespace intentscope::hmm
