#pragma once

// Seeded random models for the hmm tests: SPD covariances with eigenvalues
// in [lo, hi) on a random orthonormal basis, and full or diagonal models
// with random start, transition and mean parameters.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>

#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::hmm {

inline Eigen::MatrixXd RandomSpd(int D, std::mt19937_64& rng, double lo = 0.2, double hi = 2.0) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::MatrixXd a(D, D);
  for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = n(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(a).householderQ();
  Eigen::VectorXd ev(D);
  for (int i = 0; i < D; ++i) ev[i] = u(rng);
  const Eigen::MatrixXd c = q * ev.asDiagonal() * q.transpose();
  return 0.5 * (c + c.transpose());
}

inline GaussianHmm RandomModel(int K, int D, std::uint64_t seed, CovarianceType type = CovarianceType::kFull) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  GaussianHmm m(K, D, type);
  Eigen::VectorXd sp(K);
  Eigen::MatrixXd tm(K, K), mu(K, D);
  for (int k = 0; k < K; ++k) sp[k] = u(rng);
  for (Eigen::Index i = 0; i < tm.size(); ++i) tm(i) = u(rng);
  for (Eigen::Index i = 0; i < mu.size(); ++i) mu(i) = 2.0 * n(rng);
  m.SetStartprob(sp / sp.sum());
  m.SetTransmat((tm.array().colwise() / tm.rowwise().sum().array()).matrix());
  m.SetMeans(mu);
  if (type == CovarianceType::kFull) {
    std::vector<Eigen::MatrixXd> c;
    for (int k = 0; k < K; ++k) c.push_back(RandomSpd(D, rng));
    m.SetCovars(c);
  } else {
    Eigen::MatrixXd v(K, D);
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = u(rng) + 0.2;
    m.SetDiagCovars(v);
  }
  return m;
}

}  // namespace intentscope::hmm
