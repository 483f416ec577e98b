#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <QStringList>

#include "engine/common/hand.h"
#include "engine/intent/intention_model.h"
#include "engine/scene/scene.h"

namespace intentscope::widgets {

class TrialFeatures;

/// One intention model's per-candidate window log-likelihoods over one trial
/// for both hands and the resulting predictions (SPEC §8): the engine's
/// intent::DecideTrial over each hand's raw feature rows — the one decision
/// path, so these are the numbers `intentscope-cli predict` writes for the
/// same model and trial. Conversions only; immutable.
class TrialScores {
 public:
  struct HandScores {
    QStringList candidates;      ///< "pick a3", "place b1", "place hand_left", in layout order
    Eigen::MatrixXd scores;      ///< frames × candidates; −inf allowed (never NaN)
    std::vector<int> predicted;  ///< per frame: candidate index, or −1 (no prediction)
  };

  /// Throws std::invalid_argument if the model does not fit the scene's
  /// feature layout (what intent::WindowClassifier throws).
  static TrialScores compute(const intent::IntentionModel& model, const scene::Scene& scene, double frameRate,
                             const TrialFeatures& features);

  const HandScores& hand(Hand hand) const { return m_hands[Index(hand)]; }
  double threshold() const { return m_threshold; }

 private:
  std::array<HandScores, 2> m_hands;
  double m_threshold = 0.0;
};

}  // namespace intentscope::widgets
