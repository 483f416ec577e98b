#pragma once

// The invalid-gaze rule of SPEC §4 over one trial: while the gaze sample is
// valid, the AOI values are the renderer's; when it is invalid (blink, tracker
// loss) the last valid values are held for up to `hold` seconds after the
// last valid sample, then all AOI values are 0 until the gaze is valid again.
// Before the first valid sample of a trial the values are 0.
//
// "Up to `hold` seconds" is counted in frames, HoldFrames(hold, frame_rate),
// not by comparing times: t_j − t_i of frames a whole hold apart lands a
// rounding error either side of `hold`, so comparing would hold some such
// frames and drop others (docs/AOI.md).
//
// Stateful per trial: call Reset() at each trial start, then Update() once per
// frame, for every frame in order. No allocation after construction.

#include <cstddef>
#include <span>
#include <vector>

#include "engine/gaze/aoi_renderer.h"
#include "engine/study/study.h"

namespace intentscope::gaze {

class AoiTracker {
 public:
  static constexpr double kDefaultHold = 0.150;  ///< s (SPEC §4)

  /// Invalid frames after the last valid one that keep its values:
  /// ⌊hold × frame_rate⌋, the frames within `hold` seconds of it, with 1e-9
  /// frames of slack so that a hold of a whole number of frames (0.15 s at
  /// 120 Hz: 18) is not lost to the rounding of the product.
  static int HoldFrames(double hold, double frame_rate);

  /// `renderer` is borrowed and must outlive the tracker; `frame_rate` in
  /// Hz, > 0; `hold` in s, ≥ 0. Throws intentscope::InputError for a
  /// non-finite or out-of-range `frame_rate` or `hold`.
  AoiTracker(AoiRenderer* renderer, double frame_rate, double hold = kDefaultHold);

  int hold_frames() const { return hold_frames_; }

  void Reset();

  /// AOI values (AOI order of the renderer, size aoi_count()) for the next
  /// frame, whose gaze is `gaze`. The renderer's poses must already be set
  /// for this frame. The span stays valid until the next call. Throws what
  /// AoiRenderer::Render throws.
  std::span<const double> Update(const study::GazeSample& gaze);

  /// Whether the last Update returned held (not freshly rendered) values.
  bool holding() const { return holding_; }

 private:
  AoiRenderer* renderer_;
  int hold_frames_;
  bool have_valid_ = false;
  bool holding_ = false;
  long frames_since_valid_ = 0;
  std::vector<double> last_valid_;
  std::vector<double> zeros_;
};

}  // namespace intentscope::gaze
