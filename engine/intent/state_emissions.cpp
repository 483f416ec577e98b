#include "engine/intent/state_emissions.h"

#include <stdexcept>

#include <Eigen/Cholesky>
#include <fmt/format.h>

namespace intentscope::intent {

StateEmissions::StateEmissions(const hmm::GaussianHmm& model, const Eigen::VectorXd& window_start)
    : model_(model),
      n_states_(model.n_components()),
      n_features_(model.n_features()),
      startprob_(model.startprob()),
      window_start_(window_start.size() == 0 ? model.startprob() : window_start),
      transmat_(model.transmat()) {
  if (window_start_.size() != n_states_)
    throw std::invalid_argument(
        fmt::format("window start distribution has {} values for {} states", window_start_.size(), n_states_));
  if (n_states_ > kMaxStates || n_features_ > kFullDims)
    throw std::invalid_argument(fmt::format("intention models support at most {} states and {} features, got {} and {}",
                                            kMaxStates, kFullDims, n_states_, n_features_));
  for (int k = 0; k < n_states_; ++k) {
    const Eigen::LLT<Eigen::MatrixXd> llt(model.covars()[k]);
    if (llt.info() != Eigen::Success)
      throw std::invalid_argument(fmt::format("covars[{}] is not positive definite", k));
  }
}

void StateEmissions::Emit(const Sample& x, ScaledEmission& out) const {
  // Sized in place (fixed capacity kMaxStates ≥ 4, as ScaledEmissions needs):
  // copying a fixed-capacity Eigen vector is a memmove call, and this runs
  // for every frame, candidate and state.
  out.log_b.resize(n_states_);
  out.b.resize(n_states_);
  model_.ScaledEmissions(x.data(), out.log_b.data(), out.b.data(), out.shift);
}

}  // namespace intentscope::intent
