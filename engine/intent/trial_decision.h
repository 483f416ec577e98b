#pragma once

// The one decision path of SPEC §8: from a trial's raw feature rows to its
// per-frame scores and predictions (threshold and tie rule included), for
// `intentscope-cli predict`, the evaluation and the desktop tool alike, so
// the same scores give the same predictions everywhere. StreamingPredictor
// decides frame by frame with the same Predict and DecisionThreshold.
//
// A likelihood-ratio model also decides by the paper's plain likelihood:
// its target HMMs are the ones a likelihood model is trained to (the same
// sequences, options and seed; only the background models are extra), and
// the ratio is only computed for windows the likelihood rule lets through,
// so one scoring pass yields both rules' decisions (DecideFramesBothRules).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "engine/intent/bimanual.h"
#include "engine/intent/window_classifier.h"
#include "engine/study/study.h"

namespace intentscope::intent {

/// Row-major, so that each frame's scores bind to Predict without a copy.
using ScoreRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Scores of a set of frames under one rule, and what they decide.
struct FrameDecisions {
  Scoring rule = Scoring::kLikelihood;
  /// What a score must exceed to be predicted (DecisionThreshold for the
  /// model's rule; the model's log-likelihood threshold for kLikelihood).
  double threshold = 0.0;
  /// frames × candidates (CandidateLayout order). −inf for a window that
  /// cannot exceed the threshold (abandoned early, see WindowClassifier::Score).
  ScoreRows scores;
  /// Per frame: Predict(scores.row(i), threshold), a candidate or kNoCandidate.
  std::vector<int> predicted;
};

/// Which windows get their full score. The decisions are the same either way.
enum class ScoredWindows {
  kAll,              ///< every window (what `predict` writes and the timelines plot)
  kPossibleWinners,  ///< a window that cannot exceed the threshold is abandoned early and
                     ///< reported as −inf (the evaluation: most wrong-phase windows cost nothing)
};

/// Scores `frames` (ascending indices into `features`, frames × columns raw
/// rows of one trial and hand) with the classifier's model under its own rule
/// and decides each frame.
FrameDecisions DecideFrames(const WindowClassifier& classifier, const Eigen::Ref<const Eigen::MatrixXd>& features,
                            const std::vector<int>& frames, ScoredWindows scored = ScoredWindows::kAll);

/// DecideFrames at every frame of the trial.
FrameDecisions DecideTrial(const WindowClassifier& classifier, const Eigen::Ref<const Eigen::MatrixXd>& features,
                           ScoredWindows scored = ScoredWindows::kAll);

/// Both rules from one scoring pass of a likelihood-ratio model: [0] the
/// paper's likelihood (threshold = the model's threshold), [1] the ratio
/// (threshold 0), with ScoredWindows::kPossibleWinners. [0] decides as
/// DecideFrames with a kLikelihood model of the same target HMMs. Throws
/// std::invalid_argument for a kLikelihood model.
std::array<FrameDecisions, 2> DecideFramesBothRules(const WindowClassifier& classifier,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& features,
                                                    const std::vector<int>& frames);

/// The intention candidate `c` of `layout` stands for (no prediction for kNoCandidate).
HandIntention IntentionOf(const CandidateLayout& layout, int c);

/// A whole trial decided for both hands, frame by frame, and the bimanual
/// rules (SPEC §10) applied to the two predictions and what each hand holds
/// (features::HeldObjects).
struct BimanualDecisions {
  std::array<FrameDecisions, 2> hands;      ///< indexed by Index(Hand)
  std::vector<BimanualIntention> bimanual;  ///< per frame
};

/// `classifiers` and `features` are indexed by Index(Hand); both hands'
/// feature rows must have trial.FrameCount() rows.
BimanualDecisions DecideBimanualTrial(const study::Trial& trial,
                                      const std::array<const WindowClassifier*, 2>& classifiers,
                                      const std::array<const Eigen::MatrixXd*, 2>& features, const scene::Scene& scene);

}  // namespace intentscope::intent
