#pragma once

// k-means with greedy k-means++ seeding (Arthur & Vassilvitskii 2007; the
// greedy variant with 2 + ⌊ln k⌋ candidates per centre, as scikit-learn's
// KMeans uses), Lloyd iterations, best of n_init restarts. Used to initialise
// the HMM means (SPEC §7); scikit-learn's RNG is not reproduced, so centres
// match scikit-learn's only up to the local optimum found.

#include <cstdint>

#include <Eigen/Core>

namespace intentscope::hmm {

struct KMeansResult {
  Eigen::MatrixXd centers;  ///< k × D, row = centre
  Eigen::VectorXi labels;   ///< N, labels(n) in [0, k)
  double inertia = 0.0;     ///< Σ_n |x_n − centre(labels(n))|²
  int iterations = 0;       ///< Lloyd iterations of the winning restart
};

/// Clusters the rows of X (N × D, row = point). Stops a restart when labels no
/// longer change or the squared centre shift is ≤ tol · mean feature variance
/// (scikit-learn's rule), or after max_iter iterations. A cluster that becomes
/// empty is moved to the point farthest from its centre. Deterministic for a
/// given seed (std::mt19937_64). Throws std::invalid_argument if k < 1,
/// N < k, n_init < 1, or X has non-finite entries.
/// The restarts run on `threads` workers (0 = all cores); the result does not
/// depend on it.
KMeansResult KMeans(const Eigen::Ref<const Eigen::MatrixXd>& X, int k, std::uint64_t seed, int n_init = 10,
                    int max_iter = 300, double tol = 1e-4, unsigned threads = 1);

}  // namespace intentscope::hmm
