#pragma once

// Per-state Gaussian log-densities of one HMM for single samples, fixed-size
// and allocation-free: the inner loop of the window classifier and the
// streaming predictor (both use this class, so their outputs agree bit for
// bit). The densities are GaussianHmm::ScaledEmissions: the four states of a
// sample in one AVX2 register where the CPU has it, the forward substitution
//   log b_k(x) = −½ (|L_k⁻¹ (x − μ_k)|² + D log 2π) − Σ_i log L_k(i, i)
// state by state otherwise (Σ_k = L_k L_kᵀ, factored once by the model).

#include <Eigen/Core>

#include "engine/hmm/gaussian_hmm.h"
#include "engine/intent/feature_set.h"
#include "engine/intent/window_forward.h"

namespace intentscope::intent {

class StateEmissions {
 public:
  using Sample = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kFullDims, 1>;

  /// `window_start`: the start distribution of windows that begin after the
  /// trial's first frame (IntentionModel::pick_window_start); empty means
  /// startprob. Throws std::invalid_argument if the model has more than
  /// kMaxStates states or kFullDims features, or window_start has the wrong size.
  explicit StateEmissions(const hmm::GaussianHmm& model, const Eigen::VectorXd& window_start = {});

  int n_states() const { return n_states_; }
  int n_features() const { return n_features_; }
  const Eigen::VectorXd& startprob() const { return startprob_; }
  /// Where a window of frames [first, …] starts from: startprob if it begins
  /// at the trial's first frame, else the window start distribution.
  const Eigen::VectorXd& StartFor(int first_frame) const { return first_frame == 0 ? startprob_ : window_start_; }
  const Eigen::MatrixXd& transmat() const { return transmat_; }

  /// Scaled emissions of one sample x (n_features values) into `out`.
  void Emit(const Sample& x, ScaledEmission& out) const;

  /// An upper bound on Emit's shift from the sample's first feature alone
  /// (GaussianHmm::FirstFeatureShiftBound).
  double ShiftBound(double x0) const { return model_.FirstFeatureShiftBound(x0); }

 private:
  hmm::GaussianHmm model_;
  int n_states_ = 0;
  int n_features_ = 0;
  Eigen::VectorXd startprob_;
  Eigen::VectorXd window_start_;
  Eigen::MatrixXd transmat_;
};

}  // namespace intentscope::intent
