#include "engine/gaze/trial_poses.h"

namespace intentscope::gaze {

TrialPoses::TrialPoses(const scene::Scene& scene) : scene_(&scene) {
  for (Hand h : kBothHands) hand_index_[Index(h)] = scene.HandIndex(h);
}

void TrialPoses::Bind(const study::Trial& trial, AoiRenderer* renderer) {
  trial_ = &trial;
  columns_.clear();
  for (std::size_t k = 0; k < trial.object_ids.size(); ++k) {
    const auto j = scene_->IndexOf(trial.object_ids[k]);
    if (!j || scene_->object(*j).kind == scene::ObjectKind::kHand) continue;
    columns_.emplace_back(*j, k);
  }
  renderer->ResetPoses();
}

void TrialPoses::Apply(std::size_t frame, AoiRenderer* renderer) const {
  for (const auto& [scene_index, column] : columns_) {
    renderer->SetPose(scene_index, trial_->ObjectPose(frame, column));
  }
  for (Hand h : kBothHands) {
    const auto j = hand_index_[Index(h)];
    if (!j) continue;
    const study::HandSample& sample = trial_->hand(h, frame);
    if (sample.valid) renderer->SetPose(*j, sample.pose);
  }
}

}  // namespace intentscope::gaze
