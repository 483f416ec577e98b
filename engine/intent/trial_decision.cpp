#include "engine/intent/trial_decision.h"

#include <limits>
#include <stdexcept>

#include "engine/features/held_object.h"

namespace intentscope::intent {
namespace {

FrameDecisions Decided(Scoring rule, double threshold, ScoreRows scores) {
  FrameDecisions out;
  out.rule = rule;
  out.threshold = threshold;
  out.scores = std::move(scores);
  out.predicted.resize(static_cast<std::size_t>(out.scores.rows()));
  for (Eigen::Index r = 0; r < out.scores.rows(); ++r)
    out.predicted[static_cast<std::size_t>(r)] = Predict(out.scores.row(r).transpose(), threshold);
  return out;
}

// What a window must be able to exceed to be scored in full: with floor =
// the decision threshold a window that cannot exceed it is abandoned, and
// Predict would never choose it.
double Floor(const WindowClassifier& classifier, ScoredWindows scored) {
  return scored == ScoredWindows::kAll ? -std::numeric_limits<double>::infinity() : classifier.threshold();
}

}  // namespace

FrameDecisions DecideFrames(const WindowClassifier& classifier, const Eigen::Ref<const Eigen::MatrixXd>& features,
                            const std::vector<int>& frames, ScoredWindows scored) {
  return Decided(classifier.scoring(), classifier.threshold(),
                 classifier.Score(features, frames, Floor(classifier, scored)));
}

FrameDecisions DecideTrial(const WindowClassifier& classifier, const Eigen::Ref<const Eigen::MatrixXd>& features,
                           ScoredWindows scored) {
  return Decided(classifier.scoring(), classifier.threshold(),
                 classifier.ScoreAll(features, Floor(classifier, scored)));
}

std::array<FrameDecisions, 2> DecideFramesBothRules(const WindowClassifier& classifier,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& features,
                                                    const std::vector<int>& frames) {
  if (classifier.scoring() != Scoring::kLikelihoodRatio)
    throw std::invalid_argument("both scoring rules need a likelihood-ratio model (its background models)");
  Eigen::MatrixXd likelihoods;
  // floor 0 (the ratio's threshold) abandons exactly the windows at or
  // below the model's threshold, which neither rule can predict.
  ScoreRows ratio = classifier.Score(features, frames, classifier.threshold(), &likelihoods);
  return {Decided(Scoring::kLikelihood, classifier.model_threshold(), std::move(likelihoods)),
          Decided(Scoring::kLikelihoodRatio, classifier.threshold(), std::move(ratio))};
}

HandIntention IntentionOf(const CandidateLayout& layout, int c) {
  HandIntention out;
  if (c == kNoCandidate) return out;
  const Candidate& candidate = layout.candidates()[static_cast<std::size_t>(c)];
  out.phase = candidate.phase;
  out.target = candidate.id;
  return out;
}

BimanualDecisions DecideBimanualTrial(const study::Trial& trial,
                                      const std::array<const WindowClassifier*, 2>& classifiers,
                                      const std::array<const Eigen::MatrixXd*, 2>& features,
                                      const scene::Scene& scene) {
  BimanualDecisions out;
  for (Hand h : kBothHands) out.hands[Index(h)] = DecideTrial(*classifiers[Index(h)], *features[Index(h)]);
  const std::array<std::string, 2> gripper_id = GripperIds(scene);
  const auto held = features::HeldObjects(trial);
  const std::size_t frames = std::min(held.size(), out.hands[0].predicted.size());
  out.bimanual.resize(frames);
  for (std::size_t t = 0; t < frames; ++t) {
    std::array<HandIntention, 2> intentions;
    std::array<std::string, 2> held_ids;
    for (Hand h : kBothHands) {
      intentions[Index(h)] = IntentionOf(classifiers[Index(h)]->layout(), out.hands[Index(h)].predicted[t]);
      if (held[t][Index(h)] >= 0) held_ids[Index(h)] = trial.object_ids[static_cast<std::size_t>(held[t][Index(h)])];
    }
    out.bimanual[t] = CombineHands(intentions, held_ids, gripper_id);
  }
  return out;
}

}  // namespace intentscope::intent
