#include "engine/gaze/trial_poses.h"

namespace intentscope::gaze {

TrialPoses::TrialPoses(const scene::Scene& scene) : scene_(&scene) {
  for (Hand h : kBothHands) hand_index_[Index(h)] = scene.HandIndex(h);
}

void TrialPoses::Bind(const study::Trial& trial, AoiRenderer* renderer) {
  trial_ = &trial;
  BindColumns(trial.object_ids, renderer);
}

void TrialPoses::BindColumns(std::span<const std::string> object_ids, AoiRenderer* renderer) {
  columns_.clear();
  for (std::size_t k = 0; k < object_ids.size(); ++k) {
    const auto j = scene_->IndexOf(object_ids[k]);
    if (!j || scene_->object(*j).kind == scene::ObjectKind::kHand) continue;
    columns_.emplace_back(*j, k);
  }
  renderer->ResetPoses();
}

void TrialPoses::Apply(std::size_t frame, AoiRenderer* renderer) const {
  const std::size_t movable = trial_->object_ids.size();
  ApplyFrame(std::span<const scene::Pose>(trial_->object_poses.data() + frame * movable, movable),
             {trial_->hand(Hand::kLeft, frame), trial_->hand(Hand::kRight, frame)}, renderer);
}

void TrialPoses::ApplyFrame(std::span<const scene::Pose> object_poses, const std::array<study::HandSample, 2>& hands,
                            AoiRenderer* renderer) const {
  for (const auto& [scene_index, column] : columns_) renderer->SetPose(scene_index, object_poses[column]);
  for (Hand h : kBothHands) {
    const auto j = hand_index_[Index(h)];
    if (!j) continue;
    const study::HandSample& sample = hands[Index(h)];
    if (sample.valid) renderer->SetPose(*j, sample.pose);
  }
}

}  // namespace intentscope::gaze
