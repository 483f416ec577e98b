#include "engine/intent/state_emissions.h"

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
    log_norm_[k] = -0.5 * n_features_ * log_2pi - chol_[k].diagonal().array().log().sum();
  }
}

void StateEmissions::Emit(const Sample& x, ScaledEmission& out) const {
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1> log_b(n_states_);
  for (int k = 0; k < n_states_; ++k) {
    Sample y = x - means_[k];
    chol_[k].triangularView<Eigen::Lower>().solveInPlace(y);
    log_b[k] = log_norm_[k] - 0.5 * y.squaredNorm();
  }
  ScaleEmission(log_b, out);
}

}  // namespace intentscope::intent
