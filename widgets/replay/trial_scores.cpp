#include "widgets/replay/trial_scores.h"

#include "engine/intent/trial_decision.h"
#include "engine/study/labels.h"
#include "widgets/replay/trial_features.h"

namespace intentscope::widgets {

TrialScores TrialScores::compute(const intent::IntentionModel& model, const scene::Scene& scene, double frameRate,
                                 const TrialFeatures& features) {
  TrialScores result;
  result.m_threshold = intent::DecisionThreshold(model);
  for (Hand h : kBothHands) {
    const intent::CandidateLayout layout =
        intent::CandidateLayout::Create(scene, h, features.columns().names(), model.other_hand_as_place_target);
    const intent::WindowClassifier classifier(model, layout, frameRate);
    HandScores& out = result.m_hands[Index(h)];
    for (const intent::Candidate& c : layout.candidates())
      out.candidates << QStringLiteral("%1 %2").arg(QString::fromUtf8(study::ToString(c.phase).data()),
                                                    QString::fromStdString(c.id));
    // The engine's one decision path, as `intentscope-cli predict` and the evaluation.
    intent::FrameDecisions decided = intent::DecideTrial(classifier, features.rows(h));
    out.scores = decided.scores;
    out.predicted = std::move(decided.predicted);
  }
  return result;
}

}  // namespace intentscope::widgets
