#pragma once

// Computes the feature table (feature_table.h) of one trial for one hand —
// the same code for recorded and simulated studies. Per frame, in order:
//
//  1. object poses: the recorded movable objects' poses and both grippers at
//     their tracked hand poses (gaze/trial_poses.h);
//  2. AOI: gaze::AoiRenderer on the frame's gaze ray, with the invalid-gaze
//     rule (hold ≤ 150 ms, then 0; gaze/aoi_tracker.h);
//  3. TPA (when enabled): one motion::TpaExtractor per hand, both reset at the
//     trial start and updated at every frame (so "acting" tables switch hands
//     without restarting a filter). The object a hand holds — the nearest
//     recorded movable object within kGraspRadius of the gripper when its
//     trigger goes down, until the trigger goes up (the rule of
//     features::HeldObjects, held_object.h) — is passed as TpaFrame::held_object;
//  4. the row: time, the row hand's trigger (gs), AOI values, TPA values of
//     the row hand (its own gripper's column 0).
//
// "acting": the picking hand for frames with time < the end of the trial's
// pick segment (from `labels` when it has one for the trial and picking
// hand, else study::DefaultLabels, i.e. the picking hand's first press),
// the placing hand from then on; the picking hand throughout when there is
// no pick segment.
//
// One extractor is not thread-safe; use one per worker. Allocation happens
// per trial (the table), never per frame.

#include <array>
#include <memory>
#include <optional>

#include "engine/features/feature_table.h"
#include "engine/features/frame_features.h"
#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/aoi_tracker.h"
#include "engine/gaze/trial_poses.h"
#include "engine/motion/tpa_extractor.h"
#include "engine/scene/scene.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::features {

class FeatureExtractor {
 public:
  /// `scene` must outlive the extractor; `frame_rate` (Hz) is the trials'
  /// (study::Study::frame_rate). Throws intentscope::InputError for invalid
  /// options (AOI, hold or TPA parameters, field named) or frame rate.
  FeatureExtractor(const scene::Scene& scene, double frame_rate, const FeatureOptions& options = {});

  const FeatureColumns& columns() const { return frame_.columns(); }
  const FeatureOptions& options() const { return options_; }

  /// The table of `trial` for `choice`. `labels` (may be null) only matters
  /// for HandChoice::kActing. Throws intentscope::InputError for a trial
  /// whose streams are not FrameCount() long, or what the renderer and TPA
  /// extractor throw (non-finite gaze or hand positions).
  FeatureTable Compute(const study::Trial& trial, HandChoice choice, const study::Labels* labels = nullptr);

  /// Both hands' tables of `trial` at once (AOI computed once for both):
  /// [Index(Hand::kLeft)] and [Index(Hand::kRight)]. `tpa_hands` selects
  /// whose TPA is computed; the other's TPA columns stay 0.
  std::array<FeatureTable, 2> ComputeBothHands(const study::Trial& trial, std::array<bool, 2> tpa_hands = {true, true});

 private:
  FeatureOptions options_;
  FrameFeatures frame_;
};

/// Trial time at which an "acting" table switches from the picking to the
/// placing hand (see above); +∞ when the trial has no pick segment.
double ActingSwitchTime(const study::Trial& trial, const study::Labels* labels);

}  // namespace intentscope::features
