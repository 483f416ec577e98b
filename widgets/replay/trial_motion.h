#pragma once

#include <string>
#include <vector>

#include <QVector3D>

#include "engine/common/hand.h"
#include "engine/study/study.h"
#include "widgets/sceneview/scene_overlay.h"

namespace intentscope::widgets {

/// One hand's TPA features over a whole trial with the geometry to draw them,
/// computed once per trial by motion::TpaExtractor (SPEC §5) so that seeking
/// is a lookup. Per frame: TPA(o) for every target, the Hobby spline to each
/// target's best approach point, and the Kalman-predicted hand path.
///
/// The held object (SPEC §5, place phase) is the trial's pick target while
/// this hand's trigger is pressed — the recording's own grasp state.
class TrialMotion {
 public:
  TrialMotion() = default;
  /// Runs the extractor over every frame of `trial`. Throws what
  /// motion::TpaExtractor throws (intentscope::InputError).
  static TrialMotion compute(const scene::Scene& scene, const study::Trial& trial, Hand hand);

  bool empty() const { return m_frames == 0; }
  Hand hand() const { return m_hand; }
  const std::vector<std::string>& targetIds() const { return m_targetIds; }
  /// TPA of target `target` at `frame`.
  double tpa(std::size_t target, std::size_t frame) const {
    return m_tpa[frame * m_targetIds.size() + target];
  }
  /// The overlay at `frame`: the predicted hand path (along the horizon of
  /// the target with the highest TPA) and every target's spline with its TPA.
  /// Empty where the extractor has no prediction.
  MotionOverlay overlayAt(std::size_t frame) const;

 private:
  static constexpr std::size_t kPoints = 9;  ///< the hand's position + the 8 samples of SPEC §5
  Hand m_hand = Hand::kRight;
  std::size_t m_frames = 0;
  std::vector<std::string> m_targetIds;
  std::vector<double> m_tpa;              ///< frame-major, frames × targets
  std::vector<char> m_hasPrediction;      ///< per frame
  std::vector<char> m_pathValid;          ///< frame-major, frames × targets
  std::vector<QVector3D> m_splines;       ///< frame-major, frames × targets × kPoints
  std::vector<QVector3D> m_handPaths;     ///< frames × kPoints
};

}  // namespace intentscope::widgets
