#include "widgets/replay/trial_motion.h"

#include <algorithm>

#include "engine/motion/tpa_extractor.h"

namespace intentscope::widgets {
namespace {
QVector3D toQt(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
}  // namespace

TrialMotion TrialMotion::compute(const scene::Scene& scene, const study::Trial& trial, Hand hand) {
  motion::TpaExtractor extractor(scene, hand);
  extractor.Reset(trial.object_ids);
  TrialMotion result;
  result.m_hand = hand;
  result.m_frames = trial.FrameCount();
  result.m_targetIds = extractor.target_ids();
  const std::size_t targets = result.m_targetIds.size();
  result.m_tpa.resize(result.m_frames * targets, 0.0);
  result.m_hasPrediction.resize(result.m_frames, 0);
  result.m_pathValid.resize(result.m_frames * targets, 0);
  result.m_splines.resize(result.m_frames * targets * kPoints);
  result.m_handPaths.resize(result.m_frames * kPoints);
  const std::optional<std::size_t> held = scene.IndexOf(trial.info.pick_target);
  const std::size_t objects = trial.object_ids.size();

  for (std::size_t f = 0; f < result.m_frames; ++f) {
    const study::HandSample& own = trial.hand(hand, f);
    const study::HandSample& other = trial.hand(Other(hand), f);
    motion::TpaFrame frame;
    frame.time = trial.time[f];
    frame.hand_position = own.pose.position;
    frame.hand_valid = own.valid;
    if (objects > 0) frame.object_poses = {trial.object_poses.data() + f * objects, objects};
    frame.other_hand_position = other.pose.position;
    frame.other_hand_valid = other.valid;
    if (own.trigger) frame.held_object = held;
    const std::span<const double> tpa = extractor.Update(frame);
    std::copy(tpa.begin(), tpa.end(), result.m_tpa.begin() + static_cast<long>(f * targets));
    if (!extractor.has_prediction()) continue;
    result.m_hasPrediction[f] = 1;
    const QVector3D start = toQt(extractor.filter().position());
    const std::span<const motion::TpaTargetPath> paths = extractor.paths();
    std::size_t best = 0;
    for (std::size_t k = 0; k < targets; ++k) {
      if (tpa[k] > tpa[best]) best = k;
      const motion::TpaTargetPath& path = paths[k];
      result.m_pathValid[f * targets + k] = path.valid ? 1 : 0;
      QVector3D* out = &result.m_splines[(f * targets + k) * kPoints];
      out[0] = start;
      for (int j = 0; j < motion::kTpaPoints; ++j) out[j + 1] = toQt(path.spline[static_cast<std::size_t>(j)]);
    }
    QVector3D* hand_out = &result.m_handPaths[f * kPoints];
    hand_out[0] = start;
    for (int j = 0; j < motion::kTpaPoints; ++j)
      hand_out[j + 1] = toQt(paths[best].hand[static_cast<std::size_t>(j)]);
  }
  return result;
}

MotionOverlay TrialMotion::overlayAt(std::size_t frame) const {
  MotionOverlay overlay;
  if (frame >= m_frames || !m_hasPrediction[frame]) return overlay;
  const std::size_t targets = m_targetIds.size();
  const QVector3D* hand = &m_handPaths[frame * kPoints];
  overlay.predictedHand.assign(hand, hand + kPoints);
  for (std::size_t k = 0; k < targets; ++k) {
    if (!m_pathValid[frame * targets + k]) continue;
    const QVector3D* spline = &m_splines[(frame * targets + k) * kPoints];
    overlay.targets.push_back({m_targetIds[k], {spline, spline + kPoints}, tpa(k, frame)});
  }
  return overlay;
}

}  // namespace intentscope::widgets
