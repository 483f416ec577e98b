#pragma once

// The invalid-gaze rule of SPEC §4 over one trial: while the gaze sample is
// valid, the AOI values are the renderer's; when it is invalid (blink, tracker
// loss) the last valid values are held for up to `hold` seconds after the
// last valid sample, then all AOI values are 0 until the gaze is valid again.
// Before the first valid sample of a trial the values are 0.
//
// Stateful per trial: call Reset() at each trial start, then Update() once per
// frame in time order. No allocation after construction.

#include <cstddef>
#include <span>
#include <vector>

#include "engine/gaze/aoi_renderer.h"
#include "engine/study/study.h"

namespace intentscope::gaze {

class AoiTracker {
 public:
  static constexpr double kDefaultHold = 0.150;  ///< s (SPEC §4)

  /// `renderer` is borrowed and must outlive the tracker; `hold` in s, ≥ 0.
  /// Throws intentscope::InputError for a negative or non-finite `hold`.
  explicit AoiTracker(AoiRenderer* renderer, double hold = kDefaultHold);

  void Reset();

  /// AOI values (AOI order of the renderer, size aoi_count()) for a frame at
  /// `time` (s, non-decreasing across calls since Reset) with gaze `gaze`. The
  /// renderer's poses must already be set for this frame. The span stays
  /// valid until the next call. Throws what AoiRenderer::Render throws.
  std::span<const double> Update(double time, const study::GazeSample& gaze);

  /// Whether the last Update returned held (not freshly rendered) values.
  bool holding() const { return holding_; }

 private:
  AoiRenderer* renderer_;
  double hold_;
  bool have_valid_ = false;
  bool holding_ = false;
  double last_valid_time_ = 0.0;
  std::vector<double> last_valid_;
  std::vector<double> zeros_;
};

}  // namespace intentscope::gaze
