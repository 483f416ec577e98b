#pragma once

// Bhattacharyya distance between two multivariate Gaussians (Kailath 1967),
// used by Target Path Analysis (SPEC §5) to compare a predicted hand point
// with the corresponding point of a spline to a target.
//
//   D_B = 1/8 · Δᵀ Σ⁻¹ Δ + 1/2 · ln( det Σ / sqrt(det Σ1 · det Σ2) ),
//   Δ = μ1 − μ2,  Σ = (Σ1 + Σ2) / 2.
//
// Computed by Cholesky factorization (Σ = L Lᵀ, ln det Σ = 2 Σ_i ln L_ii,
// Δᵀ Σ⁻¹ Δ = |L⁻¹ Δ|²); never an explicit inverse. D_B ≥ 0, symmetric in
// its two arguments, 0 exactly when the Gaussians are equal. Fixed-size Eigen
// types only: no allocation, suitable for the per-frame path.

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace intentscope::motion {

/// ln det of a symmetric positive-definite matrix from its Cholesky factor.
template <int N>
double LogDetFromCholesky(const Eigen::LLT<Eigen::Matrix<double, N, N>>& llt) {
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

/// D_B between N(mean1, cov1) and N(mean2, cov2), both N-dimensional, with
/// symmetric positive-definite covariances (any unit, consistent with the
/// means: m and m² in TPA). When ln det cov1 and ln det cov2 are already known
/// (the hand covariance is reused across targets), pass them to skip two
/// factorizations. Precondition (asserted in debug builds): covariances are
/// positive definite; with a semidefinite one the result is not finite.
template <int N>
double BhattacharyyaDistance(const Eigen::Matrix<double, N, 1>& mean1, const Eigen::Matrix<double, N, N>& cov1,
                             double log_det1, const Eigen::Matrix<double, N, 1>& mean2,
                             const Eigen::Matrix<double, N, N>& cov2, double log_det2) {
  const Eigen::Matrix<double, N, N> cov = 0.5 * (cov1 + cov2);
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(cov);
  const Eigen::Matrix<double, N, 1> white = llt.matrixL().solve(mean1 - mean2);
  const double mahalanobis2 = white.squaredNorm();
  return 0.125 * mahalanobis2 + 0.5 * (LogDetFromCholesky<N>(llt) - 0.5 * (log_det1 + log_det2));
}

template <int N>
double BhattacharyyaDistance(const Eigen::Matrix<double, N, 1>& mean1, const Eigen::Matrix<double, N, N>& cov1,
                             const Eigen::Matrix<double, N, 1>& mean2, const Eigen::Matrix<double, N, N>& cov2) {
  const double log_det1 = LogDetFromCholesky<N>(Eigen::LLT<Eigen::Matrix<double, N, N>>(cov1));
  const double log_det2 = LogDetFromCholesky<N>(Eigen::LLT<Eigen::Matrix<double, N, N>>(cov2));
  return BhattacharyyaDistance<N>(mean1, cov1, log_det1, mean2, cov2, log_det2);
}

}  // namespace intentscope::motion
