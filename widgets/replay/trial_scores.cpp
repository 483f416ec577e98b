#include "widgets/replay/trial_scores.h"

#include "engine/intent/window_classifier.h"
#include "engine/study/labels.h"
#include "widgets/replay/trial_features.h"

namespace intentscope::widgets {

TrialScores TrialScores::compute(const intent::IntentionModel& model, const scene::Scene& scene,
                                 double frameRate, const TrialFeatures& features) {
  TrialScores result;
  result.m_threshold = intent::DecisionThreshold(model);
  for (Hand h : kBothHands) {
    const intent::CandidateLayout layout = intent::CandidateLayout::Create(
        scene, h, features.columns().names(), model.other_hand_as_place_target);
    const intent::WindowClassifier classifier(model, layout, frameRate);
    HandScores& out = result.m_hands[Index(h)];
    for (const intent::Candidate& c : layout.candidates())
      out.candidates << QStringLiteral("%1 %2").arg(QString::fromUtf8(study::ToString(c.phase).data()),
                                                    QString::fromStdString(c.id));
    out.scores = classifier.ScoreAll(features.rows(h));
    out.predicted.resize(static_cast<std::size_t>(out.scores.rows()));
    for (Eigen::Index f = 0; f < out.scores.rows(); ++f)
      out.predicted[static_cast<std::size_t>(f)] = intent::Predict(out.scores.row(f).transpose(), result.m_threshold);
  }
  return result;
}

}  // namespace intentscope::widgets
