#include "engine/features/frame_features.h"

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::features {

void CheckStreams(const study::Trial& trial) {
  const std::size_t n = trial.FrameCount();
  auto fail = [&](const char* field, std::size_t got) {
    throw InputError(trial.info.id, 0, 0, field, fmt::format("expected {} samples (one per frame), got {}", n, got));
  };
  if (trial.gaze.size() != n) fail("gaze", trial.gaze.size());
  for (Hand h : kBothHands) {
    if (trial.hands[Index(h)].size() != n)
      fail(h == Hand::kLeft ? "hands.left" : "hands.right", trial.hands[Index(h)].size());
  }
  if (trial.object_poses.size() != n * trial.object_ids.size()) {
    fail("object_poses", trial.object_poses.size());
  }
}

FrameInput InputAt(const study::Trial& trial, std::size_t frame) {
  const std::size_t movable = trial.object_ids.size();
  FrameInput in;
  in.time = trial.time[frame];
  in.gaze = trial.gaze[frame];
  in.hands = {trial.hand(Hand::kLeft, frame), trial.hand(Hand::kRight, frame)};
  in.object_poses = std::span<const scene::Pose>(trial.object_poses.data() + frame * movable, movable);
  return in;
}

FrameFeatures::FrameFeatures(const scene::Scene& scene, double frame_rate, const FeatureOptions& options)
    : scene_(&scene),
      options_(options),
      columns_(scene, options.with_tpa),
      renderer_(scene, options.aoi),
      tracker_(&renderer_, frame_rate, options.invalid_gaze_hold),
      poses_(scene) {
  for (Hand h : kBothHands) rows_[Index(h)] = Eigen::RowVectorXd::Zero(columns_.size());
  if (!options.with_tpa) return;
  for (Hand h : kBothHands) {
    tpa_[Index(h)] = std::make_unique<motion::TpaExtractor>(scene, h, options.tpa);
    for (const std::string& id : tpa_[Index(h)]->target_ids()) {
      const auto column = columns_.Find("tpa_" + id);
      // Every TPA target is a pickable, placeable or gripper, hence a column.
      tpa_column_[Index(h)].push_back(column ? *column : -1);
    }
  }
}

void FrameFeatures::Reset(std::span<const std::string> object_ids, std::array<bool, 2> hands) {
  scene_of_column_.assign(object_ids.size(), std::nullopt);
  for (std::size_t k = 0; k < object_ids.size(); ++k) scene_of_column_[k] = scene_->IndexOf(object_ids[k]);
  poses_.BindColumns(object_ids, &renderer_);
  tracker_.Reset();
  held_ = {-1, -1};
  for (GraspTracker& g : grasp_) g.Reset();
  active_ = hands;
  for (Hand h : kBothHands) {
    rows_[Index(h)].setZero();
    if (tpa_[Index(h)] && active_[Index(h)]) tpa_[Index(h)]->Reset(object_ids);
  }
}

void FrameFeatures::Update(const FrameInput& frame) {
  poses_.ApplyFrame(frame.object_poses, frame.hands, &renderer_);
  const std::span<const double> aoi = tracker_.Update(frame.gaze);
  for (Hand h : kBothHands) {
    Eigen::RowVectorXd& row = rows_[Index(h)];
    row[FeatureColumns::kTimeColumn] = frame.time;
    row[FeatureColumns::kGsColumn] = frame.hands[Index(h)].trigger ? 1.0 : 0.0;
    for (int k = 0; k < columns_.aoi_count(); ++k) row[columns_.aoi_begin() + k] = aoi[static_cast<std::size_t>(k)];
  }
  for (Hand h : kBothHands) {
    const study::HandSample& sample = frame.hands[Index(h)];
    held_[Index(h)] = grasp_[Index(h)].Update(
        sample.trigger, sample.pose.position, static_cast<int>(frame.object_poses.size()),
        [&](int k) -> const Eigen::Vector3d& { return frame.object_poses[static_cast<std::size_t>(k)].position; });
  }
  if (!options_.with_tpa) return;
  for (Hand h : kBothHands) {
    if (!active_[Index(h)]) continue;
    const study::HandSample& sample = frame.hands[Index(h)];
    const study::HandSample& other = frame.hands[Index(Other(h))];
    motion::TpaFrame in;
    in.time = frame.time;
    in.hand_position = sample.pose.position;
    in.hand_valid = sample.valid;
    in.object_poses = frame.object_poses;
    in.other_hand_position = other.pose.position;
    in.other_hand_valid = other.valid;
    if (held_[Index(h)] >= 0) in.held_object = scene_of_column_[static_cast<std::size_t>(held_[Index(h)])];
    const std::span<const double> tpa = tpa_[Index(h)]->Update(in);
    const std::vector<int>& cols = tpa_column_[Index(h)];
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] >= 0) rows_[Index(h)][cols[k]] = tpa[k];
  }
}

}  // namespace intentscope::features
