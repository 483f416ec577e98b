#include "engine/intent/state_emissions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <fmt/format.h>

namespace intentscope::intent {

StateEmissions::StateEmissions(const hmm::GaussianHmm& model, const Eigen::VectorXd& window_start)
    : n_states_(model.n_components()),
      n_features_(model.n_features()),
      startprob_(model.startprob()),
      window_start_(window_start.size() == 0 ? model.startprob() : window_start),
      transmat_(model.transmat()) {
  if (window_start_.size() != n_states_)
    throw std::invalid_argument(fmt::format("window start distribution has {} values for {} states",
                                            window_start_.size(), n_states_));
  if (n_states_ > kMaxStates || n_features_ > kFullDims)
    throw std::invalid_argument(fmt::format("intention models support at most {} states and {} features, got {} and {}",
                                            kMaxStates, kFullDims, n_states_, n_features_));
  const double log_2pi = std::log(2.0 * std::numbers::pi);
  for (int k = 0; k < n_states_; ++k) {
    means_[k] = model.means().row(k).transpose();
    const Eigen::LLT<Eigen::MatrixXd> llt(model.covars()[k]);
    if (llt.info() != Eigen::Success)
      throw std::invalid_argument(fmt::format("covars[{}] is not positive definite", k));
    chol_[k] = llt.matrixL();
    inv_diag_[k] = chol_[k].diagonal().cwiseInverse();
    log_norm_[k] = -0.5 * n_features_ * log_2pi - chol_[k].diagonal().array().log().sum();
    max_log_norm_ = std::max(max_log_norm_, log_norm_[k]);
  }
}

void StateEmissions::Emit(const Sample& x, ScaledEmission& out) const {
  // Written in place: copying a fixed-capacity Eigen vector is a memmove call,
  // and this runs for every frame, candidate and state.
  const int d = n_features_;
  out.log_b.resize(n_states_);
  for (int k = 0; k < n_states_; ++k) {
    // Forward substitution y = L⁻¹(x − μ) by hand: D ≤ 8, and Eigen's
    // triangular solver for dynamic sizes is an out-of-line generic kernel.
    double y[kFullDims];
    double norm = 0.0;
    const Matrix& L = chol_[k];
    for (int i = 0; i < d; ++i) {
      double v = x[i] - means_[k][i];
      for (int j = 0; j < i; ++j) v -= L(i, j) * y[j];
      y[i] = v * inv_diag_[k][i];
      norm += y[i] * y[i];
    }
    out.log_b[k] = log_norm_[k] - 0.5 * norm;
  }
  ScaleLogEmissionInPlace(out);
}

}  // namespace intentscope::intent
