#include "engine/features/feature_extractor.h"

#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::features {

namespace {

void CheckStreams(const study::Trial& trial) {
  const std::size_t n = trial.FrameCount();
  auto fail = [&](const char* field, std::size_t got) {
    throw InputError(trial.info.id, 0, 0, field,
                     fmt::format("expected {} samples (one per frame), got {}", n, got));
  };
  if (trial.gaze.size() != n) fail("gaze", trial.gaze.size());
  for (Hand h : kBothHands) {
    if (trial.hands[Index(h)].size() != n) fail(h == Hand::kLeft ? "hands.left" : "hands.right",
                                                trial.hands[Index(h)].size());
  }
  if (trial.object_poses.size() != n * trial.object_ids.size()) {
    fail("object_poses", trial.object_poses.size());
  }
}

}  // namespace

double ActingSwitchTime(const study::Trial& trial, const study::Labels* labels) {
  const Hand picking = study::PickingHand(trial.info.block);
  auto pick_end = [&](const study::Labels& segments) -> std::optional<double> {
    for (const study::Segment& s : segments) {
      if (s.trial == trial.info.id && s.phase == study::Phase::kPick && s.hand == picking) {
        return s.end;
      }
    }
    return std::nullopt;
  };
  if (labels != nullptr) {
    if (auto end = pick_end(*labels)) return *end;
  }
  if (auto end = pick_end(study::DefaultLabels(trial))) return *end;
  return std::numeric_limits<double>::infinity();
}

FeatureExtractor::FeatureExtractor(const scene::Scene& scene, const FeatureOptions& options)
    : scene_(&scene),
      options_(options),
      columns_(scene, options.with_tpa),
      renderer_(scene, options.aoi),
      tracker_(&renderer_, options.invalid_gaze_hold),
      poses_(scene) {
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

FeatureTable FeatureExtractor::Compute(const study::Trial& trial, HandChoice choice,
                                       const study::Labels* labels) {
  CheckStreams(trial);
  const std::size_t frames = trial.FrameCount();
  const std::size_t movable = trial.object_ids.size();
  FeatureTable table;
  table.trial = trial.info.id;
  table.choice = choice;
  table.columns = columns_.names();
  table.values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames), columns_.size());
  table.hand.resize(frames);

  const double switch_time =
      choice == HandChoice::kActing ? ActingSwitchTime(trial, labels) : 0.0;
  const Hand picking = study::PickingHand(trial.info.block);
  const Hand placing = study::PlacingHand(trial.info.block);

  // Scene index of each recorded movable column (for the held object).
  std::vector<std::optional<std::size_t>> scene_of_column(movable);
  for (std::size_t k = 0; k < movable; ++k) scene_of_column[k] = scene_->IndexOf(trial.object_ids[k]);

  poses_.Bind(trial, &renderer_);
  tracker_.Reset();
  std::array<int, 2> held = {-1, -1};
  std::array<bool, 2> pressed = {false, false};
  // Hands whose TPA rows are needed; the other's extractor is not run.
  std::array<bool, 2> needed = {choice != HandChoice::kRight, choice != HandChoice::kLeft};
  if (choice == HandChoice::kActing) {
    needed = {false, false};
    needed[Index(picking)] = needed[Index(placing)] = true;
  }
  if (options_.with_tpa) {
    for (Hand h : kBothHands) {
      if (needed[Index(h)]) tpa_[Index(h)]->Reset(trial.object_ids);
    }
  }

  for (std::size_t f = 0; f < frames; ++f) {
    const auto row = static_cast<Eigen::Index>(f);
    const double time = trial.time[f];
    Hand hand = Hand::kRight;
    switch (choice) {
      case HandChoice::kLeft:
        hand = Hand::kLeft;
        break;
      case HandChoice::kRight:
        hand = Hand::kRight;
        break;
      case HandChoice::kActing:
        hand = time < switch_time ? picking : placing;
        break;
    }
    table.hand[f] = hand;
    table.values(row, FeatureColumns::kTimeColumn) = time;
    table.values(row, FeatureColumns::kGsColumn) = trial.hand(hand, f).trigger ? 1.0 : 0.0;

    poses_.Apply(f, &renderer_);
    const std::span<const double> aoi = tracker_.Update(time, trial.gaze[f]);
    for (int k = 0; k < columns_.aoi_count(); ++k) {
      table.values(row, columns_.aoi_begin() + k) = aoi[static_cast<std::size_t>(k)];
    }
    if (!options_.with_tpa) continue;

    const std::span<const scene::Pose> object_poses(
        trial.object_poses.data() + f * movable, movable);
    for (Hand h : kBothHands) {
      const study::HandSample& sample = trial.hand(h, f);
      // Grasp: a press takes the nearest movable object within reach.
      if (sample.trigger && !pressed[Index(h)]) {
        double best = kGraspRadius;
        held[Index(h)] = -1;
        for (std::size_t k = 0; k < movable; ++k) {
          const double d = (object_poses[k].position - sample.pose.position).norm();
          if (d < best) {
            best = d;
            held[Index(h)] = static_cast<int>(k);
          }
        }
      } else if (!sample.trigger) {
        held[Index(h)] = -1;
      }
      pressed[Index(h)] = sample.trigger;
    }
    for (Hand h : kBothHands) {
      if (!needed[Index(h)]) continue;
      const study::HandSample& sample = trial.hand(h, f);
      const study::HandSample& other = trial.hand(Other(h), f);
      motion::TpaFrame in;
      in.time = time;
      in.hand_position = sample.pose.position;
      in.hand_valid = sample.valid;
      in.object_poses = object_poses;
      in.other_hand_position = other.pose.position;
      in.other_hand_valid = other.valid;
      if (held[Index(h)] >= 0) in.held_object = scene_of_column[static_cast<std::size_t>(held[Index(h)])];
      const std::span<const double> tpa = tpa_[Index(h)]->Update(in);
      if (h != hand) continue;
      const std::vector<int>& cols = tpa_column_[Index(h)];
      for (std::size_t k = 0; k < cols.size(); ++k) {
        if (cols[k] >= 0) table.values(row, cols[k]) = tpa[k];
      }
    }
  }
  return table;
}

}  // namespace intentscope::features
