#pragma once

// Gaussian-emission hidden Markov model (SPEC §7), semantically compatible with
// hmmlearn 0.3.3's GaussianHMM (implementation "log"); docs/HMM.md has the
// details, the robustness rules and the JSON format.
//
// Model, K states, D features:
//   P(z_0 = k)            = startprob(k)                       (K)
//   P(z_{t+1}=j | z_t=i)  = transmat(i, j), rows sum to 1      (K × K, row = from-state)
//   p(x_t | z_t = k)      = N(x_t; means.row(k), covars(k))    (means K × D, covars(k) D × D)
// Log(0) = −inf is allowed in startprob/transmat; such structural zeros stay
// exactly zero through EM.
//
// Orientation of data: a sequence is a (T × D) matrix, row t = sample x_t.
// Column-major (Eigen's default, Eigen::MatrixXd) is the native layout: every
// entry point takes Eigen::Ref<const Eigen::MatrixXd>, which binds without a
// copy to a MatrixXd or to a block of one (X.middleRows(t0, T)); a row-major
// argument is accepted but is first copied to a temporary (an allocation).
// Many sequences are given as a list of (T_i × D) matrices, or hmmlearn-style
// as one stacked (N × D) matrix with lengths (Σ lengths = N).
//
// Numerics: emissions use the Cholesky factor L_k of covars(k) (cached, with
// log det), log N = −½(|L_k⁻¹(x − μ_k)|² + D log 2π + log det Σ_k). Forward–
// backward runs scaled (Rabiner) by default, which is exactly the log-space
// recursion up to rounding; a sequence whose scaling underflows, or that
// could have lost a state below the doubles' range (a transmat entry below
// 1e-30 and the scale factors' product below e^-600), is redone in log
// space, renormalised at every step (Implementation::kLog runs hmmlearn's
// log-space recursion as it is). Viterbi is always in log space with
// hmmlearn's tie rules. No result is ever NaN. The
// hot loops run AVX2 + FMA code where the CPU has it (kernel_dispatch.h).
//
// Errors: bad shapes, non-stochastic probabilities, non-SPD covariances or
// non-finite data throw std::invalid_argument with the offending field (JSON
// loaders in hmm_json.h turn those into intentscope::InputError).

#include <atomic>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace intentscope::hmm {

enum class CovarianceType { kFull, kDiag };
enum class Implementation { kScaling, kLog };

/// One sequence, or a block of a bigger matrix: (T × D), row = sample.
using SequenceRef = Eigen::Ref<const Eigen::MatrixXd>;

/// Options of GaussianHmm::Fit. Defaults are hmmlearn 0.3.3's.
struct FitOptions {
  int n_iter = 10;
  /// Stop when an iteration's log-likelihood gain is below tol (tol = 0 stops
  /// at the first negative gain; −inf always runs n_iter iterations).
  double tol = 1e-2;
  /// Parameters re-estimated by the M-step: any of 's' startprob, 't'
  /// transmat, 'm' means, 'c' covars.
  std::string params = "stmc";
  /// Parameters initialised from the data before EM: 's','t' uniform, 'm'
  /// k-means++ centres, 'c' pooled sample covariance + min_covar·I. "" keeps
  /// the model's current parameters (what the CLI's `hmm fit --init` does).
  std::string init_params = "stmc";
  double min_covar = 1e-3;
  /// Variance floor as a fraction of the training data's variance per
  /// dimension: after every M-step no state's variance (diagonal entry) may
  /// fall below variance_floor × var(x_d) (HTK's variance floor, HCompV -f).
  /// When on, every M-step covariance also gets min_covar·I added first (so no
  /// direction has less variance than min_covar). 0 (hmmlearn) = off.
  double variance_floor = 0.0;
  std::uint64_t seed = 0;  ///< k-means++ RNG (std::mt19937_64)
  int kmeans_n_init = 10;  ///< k-means restarts; the lowest inertia wins
  unsigned threads = 0;    ///< E-step workers; 0 = all cores. Results do not depend on it.
  Implementation implementation = Implementation::kScaling;
  /// Checked before the initialisation and before every iteration: once set,
  /// Fit throws FitCancelled (the model then holds the last completed
  /// iteration's parameters, or its initialisation). Null = never.
  const std::atomic<bool>* cancel = nullptr;
};

/// Thrown by Fit when FitOptions::cancel is set.
struct FitCancelled : std::runtime_error {
  FitCancelled() : std::runtime_error("fit cancelled") {}
};

/// What Fit did. Iteration i's log-likelihood is computed under the parameters
/// *before* its M-step (hmmlearn's monitor_.history).
struct FitResult {
  std::vector<double> history;
  int iterations = 0;
  /// True iff the gain criterion stopped EM (unlike hmmlearn's
  /// monitor_.converged, reaching n_iter alone does not count).
  bool converged = false;
  double log_likelihood = 0.0;  ///< history.back() (−inf if no iteration ran)
  /// Robustness events, summed over iterations (docs/HMM.md): a state with
  /// total responsibility < kStarvedPosterior keeps its previous mean,
  /// covariance and transmat row; a re-estimated covariance that is not
  /// numerically SPD gets min_covar·I added; a sequence with log-likelihood
  /// −inf contributes no statistics.
  int starved_states = 0;
  int regularized_covariances = 0;
  int skipped_sequences = 0;
};

/// E-step sufficient statistics, summed over sequences, with hmmlearn's names
/// and raw (uncentred) moments: start(k) = Σ γ_0(k); trans(i, j) = Σ_t ξ_t(i, j);
/// post(k) = Σ_t γ_t(k); obs (K × D) = Σ_t γ_t(k) x_tᵀ; obs_obs_t[k] (D × D)
/// = Σ_t γ_t(k) x_t x_tᵀ (full) or its diagonal (diag, stored as diagonal).
struct SufficientStatistics {
  double log_likelihood = 0.0;
  int n_sequences = 0;
  Eigen::VectorXd start, post;
  Eigen::MatrixXd trans, obs;
  std::vector<Eigen::MatrixXd> obs_obs_t;
};

/// Result of ScoreSamples: log-likelihood and posteriors γ (T × K), γ(t, k) =
/// P(z_t = k | X); for stacked input, rows follow the stacked samples.
struct Posteriors {
  double log_likelihood = 0.0;
  Eigen::MatrixXd posteriors;
};

/// Viterbi: log P(X, best path) and the path (T), states in [0, K).
struct ViterbiPath {
  double log_prob = 0.0;
  std::vector<int> states;
};

/// Draws from the model: X (T × D) and the hidden states (T).
struct SampleResult {
  Eigen::MatrixXd X;
  std::vector<int> states;
};

/// State with total responsibility below this (expected samples) is "starved".
inline constexpr double kStarvedPosterior = 1e-8;

class GaussianHmm {
 public:
  /// A valid model: uniform startprob/transmat, zero means, identity covars.
  /// Throws std::invalid_argument unless n_components ≥ 1 and n_features ≥ 1.
  GaussianHmm(int n_components, int n_features, CovarianceType type = CovarianceType::kFull);

  int n_components() const { return n_components_; }
  int n_features() const { return n_features_; }
  CovarianceType covariance_type() const { return type_; }
  const Eigen::VectorXd& startprob() const { return startprob_; }
  const Eigen::MatrixXd& transmat() const { return transmat_; }
  const Eigen::MatrixXd& means() const { return means_; }
  /// covars(k): D × D (diagonal matrices for kDiag).
  const std::vector<Eigen::MatrixXd>& covars() const { return covars_; }
  /// K × D variances, row k = diagonal of covars(k) (any type).
  Eigen::MatrixXd DiagonalCovars() const;

  /// Setters validate (entries ≥ 0, sums within 1e-8 of 1; covariances
  /// symmetric (np.allclose) and positive definite; diag covars given as
  /// K × D variances > 0) and refresh the cached factors. Throw
  /// std::invalid_argument naming the field and entry; the model is unchanged.
  void SetStartprob(const Eigen::VectorXd& startprob);
  void SetTransmat(const Eigen::MatrixXd& transmat);
  void SetMeans(const Eigen::MatrixXd& means);
  void SetCovars(const std::vector<Eigen::MatrixXd>& covars);  ///< K of D × D
  void SetDiagCovars(const Eigen::MatrixXd& variances);        ///< K × D

  /// log N(x_t | μ_k, Σ_k): (T × K).
  Eigen::MatrixXd LogEmissions(const SequenceRef& X) const;

  /// Total log-likelihood log p(X) of one sequence; for several, the plain sum.
  double Score(const SequenceRef& X) const;
  double Score(const SequenceRef& X, std::span<const Eigen::Index> lengths) const;
  double Score(std::span<const Eigen::MatrixXd> sequences) const;
  /// Per-sequence log-likelihoods (one entry per length / list element).
  Eigen::VectorXd ScorePerSequence(const SequenceRef& X, std::span<const Eigen::Index> lengths,
                                   unsigned threads = 1) const;
  Eigen::VectorXd ScorePerSequence(std::span<const Eigen::MatrixXd> sequences, unsigned threads = 1) const;

  /// One sample's emissions, allocation-free (the online classifier's
  /// per-frame step): log_b[k] = log N(x | μ_k, Σ_k), shift = max_k log_b[k]
  /// and b[k] = exp(log_b[k] − shift) — 0 where log_b is −inf, all 0 and
  /// shift −inf when every state's is. x holds n_features finite values;
  /// log_b and b hold max(4, n_components) (the AVX2 kernel writes 4 lanes).
  /// Throws std::invalid_argument for more than 64 features.
  void ScaledEmissions(const double* x, double* log_b, double* b, double& shift) const;
  /// An upper bound on ScaledEmissions' shift from the sample's first
  /// feature x0 alone: |L_k⁻¹(x − μ_k)|² ≥ ((x0 − μ_k0) / L_k(0, 0))². A few
  /// operations per state; lets a caller drop a window that cannot reach a
  /// floor before computing its emissions.
  double FirstFeatureShiftBound(double x0) const;

  /// kLog computes exactly hmmlearn's log-space recursion (for checking; on
  /// long outlier sequences its posteriors are up to 3e-8 off where the
  /// default's are 3e-13, docs/HMM.md).
  Posteriors ScoreSamples(const SequenceRef& X, Implementation implementation = Implementation::kScaling) const;
  Posteriors ScoreSamples(const SequenceRef& X, std::span<const Eigen::Index> lengths,
                          Implementation implementation = Implementation::kScaling) const;

  ViterbiPath Decode(const SequenceRef& X) const;
  /// Sums the log-probabilities and concatenates the paths (hmmlearn).
  ViterbiPath Decode(const SequenceRef& X, std::span<const Eigen::Index> lengths) const;

  /// T samples from the model with a seeded std::mt19937_64 (Box–Muller and
  /// inverse-CDF draws written out, so results do not depend on the standard
  /// library). Throws std::invalid_argument if T < 0.
  SampleResult Sample(int T, std::uint64_t seed) const;

  /// Baum–Welch (SPEC §7) over many sequences, in place. The E-step is
  /// parallel over sequences (ParallelFor) with a fixed reduction order, so
  /// the fitted model does not depend on options.threads. Throws
  /// std::invalid_argument on bad shapes, non-finite data, unknown letters in
  /// params/init_params, or fewer samples than states when 'm' is initialised.
  FitResult Fit(const SequenceRef& X, std::span<const Eigen::Index> lengths, const FitOptions& options = {});
  FitResult Fit(std::span<const Eigen::MatrixXd> sequences, const FitOptions& options = {});

  /// One E-step (what Fit accumulates before each M-step).
  SufficientStatistics ComputeStatistics(std::span<const Eigen::MatrixXd> sequences,
                                         Implementation implementation = Implementation::kScaling,
                                         unsigned threads = 1) const;

 private:
  friend struct HmmInternals;
  friend struct FitDriver;
  void RefreshCache();

  int n_components_;
  int n_features_;
  CovarianceType type_;
  Eigen::VectorXd startprob_;
  Eigen::MatrixXd transmat_;
  Eigen::MatrixXd means_;
  std::vector<Eigen::MatrixXd> covars_;

  // Cache, refreshed by every setter and by Fit.
  Eigen::VectorXd log_startprob_;
  Eigen::MatrixXd log_transmat_;   // K × K
  Eigen::MatrixXd transmat_t_;     // transmatᵀ, for contiguous column access
  Eigen::MatrixXd chol_;           // D × (K·D): L_k in columns [kD, kD + D)
  Eigen::MatrixXd inv_diag_;       // D × K: 1 / L_k(i, i)
  Eigen::MatrixXd unit_chol_;      // D × (K·D): L_k(i, j) / L_k(i, i) (the AVX2 kernel's)
  Eigen::VectorXd window_lanes_;   // K ≤ 4, D ≤ 8: the AVX2 window lanes (avx2_kernels.h), else empty
  Eigen::VectorXd log_norm_;       // K: −½(D log 2π + log det Σ_k)
  bool dense_transitions_ = true;  // every transmat entry ≥ kMinDenseTransition (hmm_internals.h)
};

}  // namespace intentscope::hmm
