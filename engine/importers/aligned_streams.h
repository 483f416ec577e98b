#pragma once

// Streams converted to the study's units and frame, at their own rates, and
// their alignment onto a trial's frame timeline (internal to
// engine/importers). The alignment is study::LoadStudy's own
// (engine/study/stream_alignment.h: linear and slerp between the bracketing
// samples, booleans held, clamped at the ends, a sample within 1 µs of a
// frame time taken as that frame's), so an imported trial is what loading
// the same samples from a study's stream files would give.
//
// Preconditions of every Align*: sample times strictly increasing and
// finite; quaternions unit; valid gaze directions non-zero; the poses of
// invalid samples finite (the last valid pose).

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "engine/common/hand.h"
#include "engine/scene/scene.h"
#include "engine/study/study.h"

namespace intentscope::importers::detail {

struct GazeSamples {
  std::vector<double> t;  ///< s, trial time
  std::vector<std::uint8_t> valid;
  std::vector<Eigen::Vector3d> origin, direction;
};

struct PoseSamples {
  std::vector<double> t;
  std::vector<scene::Pose> pose;
};

struct HandSamples {
  std::vector<double> t;
  std::vector<std::uint8_t> valid, trigger;
  std::vector<scene::Pose> pose;
};

struct FlagSamples {
  std::vector<double> t;
  std::vector<std::uint8_t> value;
};

/// Frame times of a trial: start + i / rate for i < floor((end − start)·rate + 1e-6) + 1.
std::vector<double> FrameTimes(double start, double end, double rate);

/// Fill trial.gaze / head / hands / object_poses on trial.time. An empty
/// gaze stream gives invalid samples, an empty head stream identity poses at
/// the origin, an empty hand stream invalid samples at the origin; every
/// object needs at least one sample.
void AlignGaze(const GazeSamples& gaze, study::Trial& trial);
void AlignHead(const PoseSamples& head, study::Trial& trial);
void AlignHand(const HandSamples& hand, Hand which, study::Trial& trial);
/// trial.object_ids must name the objects of `objects`, in order.
void AlignObjects(const std::vector<PoseSamples>& objects, study::Trial& trial);
/// Replaces hand `which`'s trigger by `flags` held from sample to sample
/// (before the first sample: the first sample's value).
void ApplyTrigger(const FlagSamples& flags, Hand which, study::Trial& trial);

/// The pose at time `t` between the bracketing samples (lerp, slerp),
/// clamped at the ends. Precondition: samples non-empty.
scene::Pose PoseAt(const PoseSamples& samples, double t);

}  // namespace intentscope::importers::detail
