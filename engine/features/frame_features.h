#pragma once

// The per-frame feature step shared by the batch tables (FeatureExtractor)
// and the streaming predictor (intent::StreamingPredictor): one frame of raw
// input in, both hands' raw feature rows out (columns of FeatureColumns), so
// that online and offline features are the same numbers by construction.
//
// Per frame: object poses into the AOI renderer (grippers follow their
// hands; gaze/trial_poses.h), AOI with the invalid-gaze rule (computed once,
// shared by both hands), the object each hand holds (a press takes the
// nearest movable object within kGraspRadius, until the release), and TPA
// of each hand (motion::TpaExtractor). No allocation in Update.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/features/feature_table.h"
#include "engine/features/held_object.h"
#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/aoi_tracker.h"
#include "engine/gaze/trial_poses.h"
#include "engine/motion/tpa_extractor.h"
#include "engine/study/study.h"

namespace intentscope::features {

struct FeatureOptions {
  gaze::AoiOptions aoi;
  double invalid_gaze_hold = gaze::AoiTracker::kDefaultHold;  ///< s
  bool with_tpa = true;
  motion::TpaParams tpa;
};

/// One frame of raw input.
struct FrameInput {
  double time = 0.0;  ///< s, increasing within a trial
  study::GazeSample gaze;
  std::array<study::HandSample, 2> hands;     ///< indexed by Index(Hand)
  std::span<const scene::Pose> object_poses;  ///< movable objects, in the columns given to Reset
};

/// Throws InputError (naming the trial and the stream) unless every stream of
/// `trial` has one sample per frame: InputAt indexes them all by frame.
void CheckStreams(const study::Trial& trial);

/// Frame `frame` of a recorded trial as FrameFeatures' input (object poses
/// in trial.object_ids' order; a view into the trial, no copy).
FrameInput InputAt(const study::Trial& trial, std::size_t frame);

class FrameFeatures {
 public:
  /// `scene` must outlive this; `frame_rate` (Hz) is the frames' (the
  /// invalid-gaze hold is counted in frames). Throws InputError for invalid
  /// options or frame rate.
  FrameFeatures(const scene::Scene& scene, double frame_rate, const FeatureOptions& options);

  const FeatureColumns& columns() const { return columns_; }

  /// Starts a trial whose frames carry the poses of `object_ids` (allocates).
  /// `hands` selects whose TPA is computed (the other's stays 0).
  void Reset(std::span<const std::string> object_ids, std::array<bool, 2> hands = {true, true});

  /// Computes both rows for the next frame (every frame of the trial, in
  /// order). Throws what the AOI renderer and TPA extractor throw
  /// (non-finite input, time not increasing).
  void Update(const FrameInput& frame);

  /// The last frame's raw row of `hand` (FeatureColumns order; "time" included).
  const Eigen::RowVectorXd& row(Hand hand) const { return rows_[Index(hand)]; }
  /// Column (in Reset's object_ids) of the object `hand` holds, or −1.
  int held(Hand hand) const { return held_[Index(hand)]; }
  /// The hand's TPA extractor (null without TPA), e.g. to draw its paths.
  const motion::TpaExtractor* tpa(Hand hand) const { return tpa_[Index(hand)].get(); }

 private:
  const scene::Scene* scene_;
  FeatureOptions options_;
  FeatureColumns columns_;
  gaze::AoiRenderer renderer_;
  gaze::AoiTracker tracker_;
  gaze::TrialPoses poses_;
  std::array<std::unique_ptr<motion::TpaExtractor>, 2> tpa_;
  std::array<std::vector<int>, 2> tpa_column_;  ///< per hand: row column of each TPA target
  std::vector<std::optional<std::size_t>> scene_of_column_;
  std::array<bool, 2> active_ = {true, true};
  std::array<GraspTracker, 2> grasp_;
  std::array<int, 2> held_ = {-1, -1};
  std::array<Eigen::RowVectorXd, 2> rows_;
};

}  // namespace intentscope::features
