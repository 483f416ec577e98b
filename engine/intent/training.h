#pragma once

// Training of the pick and place models (SPEC §8): the pick HMM on every pick
// segment rearranged for its true target, the place HMM likewise on place
// segments (paper §IV). Sequences are whole segments, frames [start, end).

#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "engine/hmm/gaussian_hmm.h"
#include "engine/intent/candidates.h"
#include "engine/intent/intention_model.h"

namespace intentscope::intent {

struct TrainingOptions {
  FeatureSet feature_set = FeatureSet::kAll;
  double window_s = kDefaultWindowS;
  double threshold = 0.0;
  bool other_hand_as_place_target = true;
  int n_states = 4;  ///< paper §IV
  /// Score windows that start inside a segment from the state occupancy
  /// instead of startprob (IntentionModel::pick_window_start).
  bool window_start_from_occupancy = true;
  /// Likelihood ratio against "not the target" models (docs/INTENT.md,
  /// "Scoring"), or the paper's plain likelihood.
  Scoring scoring = Scoring::kLikelihoodRatio;
  /// hmmlearn's defaults (full covariances, k-means init, tol 1e-2) with
  /// more iterations than its 10, a fixed seed, and min_covar 1e-5 instead of
  /// 1e-3: the rearranged AOI dims (and the TPA dims) sum to 1 by
  /// construction and GS is constant within a phase, so the M-step
  /// covariances are singular and get min_covar·I; with 1e-3 a pick window
  /// that has a frame or two of GS = 1 still scores above 0 (docs/INTENT.md).
  hmm::FitOptions fit = [] {
    hmm::FitOptions o;
    o.n_iter = 20;
    o.seed = 2022;
    o.min_covar = 1e-5;
    o.variance_floor = 0.01;
    o.tol = -std::numeric_limits<double>::infinity();
    return o;
  }();
};

/// The rearranged, reduced sequence of candidate `candidate` over frames
/// [first, end) of a raw feature table (frames × columns): (end − first) × |dims|.
Eigen::MatrixXd RearrangedSequence(const CandidateLayout& layout, const Eigen::Ref<const Eigen::MatrixXd>& features,
                                   int first, int end, int candidate, FeatureSet set);

/// The training sequences of one phase: each segment rearranged for its
/// target, and (for Scoring::kLikelihoodRatio) for a candidate that is not.
struct PhaseSequences {
  std::vector<Eigen::MatrixXd> target;
  std::vector<Eigen::MatrixXd> background;
};

/// Fits the models (two, or four with background models). Throws
/// std::invalid_argument if a phase has no sequence or fewer samples than
/// states. `provenance` is stored as given, with the fit summaries filled in.
IntentionModel TrainIntentionModel(const PhaseSequences& pick, const PhaseSequences& place,
                                   const TrainingOptions& options, Provenance provenance);

/// What TrainIntentionModel takes, for training several models at once
/// (the sequences stay the caller's).
struct ModelTraining {
  const PhaseSequences* pick = nullptr;
  const PhaseSequences* place = nullptr;
  TrainingOptions options;
  Provenance provenance;
};

/// Several models at once (cross-validation folds): every HMM fit of every
/// model is one job, handed out largest first over `threads` workers (0 =
/// all cores), so a worker whose fit ends early takes another model's
/// instead of waiting for the slowest fit of its own. Each model equals
/// TrainIntentionModel's on the same input (fits do not depend on the
/// schedule). Throws as TrainIntentionModel does.
std::vector<IntentionModel> TrainIntentionModels(std::span<const ModelTraining> models, unsigned threads);

/// The non-target candidate a segment's background sequence is rearranged
/// for: the `ordinal`-th segment of its phase with target `truth` among the
/// phase's candidates [first, end) gets the (ordinal mod (n − 1))-th other
/// one after it, so every non-target is used equally often. −1 if the phase
/// has a single candidate.
int BackgroundCandidate(int truth, int first, int end, std::size_t ordinal);

}  // namespace intentscope::intent
