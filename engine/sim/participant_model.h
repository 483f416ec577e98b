#pragma once

// Per-participant behaviour parameters of the simulated study (SPEC §3,
// docs/SIMULATION.md lists every one with its distribution and source).
// Drawn once per participant from a stream seeded by (seed, participant), so
// a participant's parameters do not depend on how many others are simulated.
//
// Units: seconds, metres, radians (angles named *_deg are degrees, which is
// how the literature states them).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/common/hand.h"
#include "engine/sim/layout.h"

namespace intentscope::sim {

struct ParticipantModel {
  std::string id;  ///< "P01", "P02", …

  // Body and view.
  Eigen::Vector3d eye;                       ///< cyclopean eye with the head turned to the rows, m
  double hidden_target = 0.5;                ///< far-row hidden fraction the eye height was solved for
  double head_gain = 0.25;                   ///< share of a gaze rotation made by the head
  double head_lag = 0.18;                    ///< s, first-order lag of the head behind the gaze target
  std::array<Eigen::Vector3d, 2> hand_rest;  ///< rest position per hand (scene rest + offset)

  // Saccades and fixations.
  double latency_mean = 0.2;               ///< s, first saccade after cue off
  double main_sequence_intercept = 0.021;  ///< s
  double main_sequence_slope = 0.0022;     ///< s per degree
  double fixation_mean = 0.26;             ///< s, within [0.15, 0.40]
  double landing_sd_deg = 0.4;             ///< saccade endpoint scatter per axis
  double undershoot = 0.07;                ///< fraction of the amplitude
  double drift_sd_deg = 0.12;              ///< stationary SD of fixational drift per axis
  double pursuit_lag = 0.07;               ///< s, gaze behind a moving target
  /// Cylinders not grasped from above (the near row): fraction (0 = centre,
  /// 1 = centroid of the visible silhouette) by which a fixation aims from
  /// the centre towards the visible silhouette's centroid (as in version 2).
  double silhouette_aim_bias = 0.6;
  /// m above the centre at which an unoccluded cylinder is fixated (the part
  /// the approaching gripper leaves visible).
  double grasp_site_raise = 0.015;
  /// Cylinders grasped from above (the far row, half hidden behind the near
  /// row): fixations aim at the grasp site, the visible side surface this
  /// far below the rim, m (Johansson et al. 2001).
  double rim_drop = 0.02;
  /// Per pickable (layout order): the point this participant fixates on it,
  /// as an offset from the cylinder's centre in world axes (= its own axes,
  /// the cylinders stand upright), m: near the centre for a cylinder grasped
  /// from the side, the visible grasp site below the rim for one grasped
  /// from above (FarRowGraspSite).
  std::vector<Eigen::Vector3d> pickable_aim_offset;

  // Eye tracker.
  double offset_deg = 0.8;    ///< calibration offset magnitude, 0.5–1.1°
  double offset_angle = 0.0;  ///< its direction in the tangent plane, rad
  double noise_deg = 0.3;     ///< RMS sample noise (radial)
  double blink_rate = 0.25;   ///< blinks per s
  double blink_mean = 0.15;   ///< s

  // Task strategy.
  /// The first saccade after cue off goes to the target (colour-guided
  /// search, Findlay 1997); otherwise to one other cylinder first.
  double p_first_target = 0.65;
  double lead_mean = 0.5;     ///< s, start of the consistent target fixation before the press
  double monitor_mean = 0.4;  ///< s, eyes on the held object after the press
  double p_mid_check = 0.25;  ///< glance back at the held object during transport
  double return_mean = 0.4;   ///< s, eyes back on the object before contact

  // Hands.
  double pick_median = 1.3;           ///< s, median pick duration over both hands
  double place_median = 2.4;          ///< s, median place duration over both hands
  double left_slowdown = 1.1;         ///< left-hand durations / right-hand durations
  double onset_mean = 0.34;           ///< s, hand movement onset after cue off
  std::array<double, 2> path_wobble;  ///< m, SD of via-point deviation per hand
};

/// Draws participant `index` (0-based) for `layout`; the eye height is solved
/// by bisection so that the far-row pickables (PickableInfo::top_grasp) are
/// hidden by `hidden_target` on average (MeasureOcclusion). Deterministic in
/// (seed, index).
ParticipantModel DrawParticipant(const SceneLayout& layout, std::uint64_t seed, int index);

/// The grasp site of pickable `index` as fixated from `eye` (an offset from
/// its centre, m): on its side surface `rim_drop` below the rim, at the
/// middle of the widest arc of the eye-facing half that the other pickables
/// leave visible at that height (arcs weighted by their projected width,
/// 1° steps). If that ring is hidden from `eye` everywhere, the centre of
/// its top. Used for the pickables grasped from above (PickableInfo::top_grasp).
Eigen::Vector3d FarRowGraspSite(const SceneLayout& layout, std::size_t index, const Eigen::Vector3d& eye,
                                double rim_drop);

}  // namespace intentscope::sim
