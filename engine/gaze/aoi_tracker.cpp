#include "engine/gaze/aoi_tracker.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

int AoiTracker::HoldFrames(double hold, double frame_rate) {
  if (!std::isfinite(hold) || hold < 0.0) {
    throw InputError("<aoi options>", 0, 0, "hold", fmt::format("expected a hold time ≥ 0 s, got {}", hold));
  }
  if (!std::isfinite(frame_rate) || frame_rate <= 0.0) {
    throw InputError("<aoi options>", 0, 0, "frame_rate",
                     fmt::format("expected a frame rate > 0 Hz, got {}", frame_rate));
  }
  const double frames = std::floor(hold * frame_rate + 1e-9);
  // Longer than any trial (study frames ≤ 1e8): the hold never ends.
  return frames >= 1e9 ? 1'000'000'000 : static_cast<int>(frames);
}

AoiTracker::AoiTracker(AoiRenderer* renderer, double frame_rate, double hold)
    : renderer_(renderer),
      hold_frames_(HoldFrames(hold, frame_rate)),
      last_valid_(renderer->aoi_count(), 0.0),
      zeros_(renderer->aoi_count(), 0.0) {}

void AoiTracker::Reset() {
  have_valid_ = false;
  holding_ = false;
  frames_since_valid_ = 0;
  std::fill(last_valid_.begin(), last_valid_.end(), 0.0);
}

std::span<const double> AoiTracker::Update(const study::GazeSample& gaze) {
  if (gaze.valid) {
    const AoiFrame frame = renderer_->Render(gaze.origin, gaze.direction);
    std::copy(frame.probability.begin(), frame.probability.end(), last_valid_.begin());
    have_valid_ = true;
    holding_ = false;
    frames_since_valid_ = 0;
    return last_valid_;
  }
  if (have_valid_ && frames_since_valid_ <= hold_frames_) ++frames_since_valid_;  // saturates: no overflow
  holding_ = have_valid_ && frames_since_valid_ <= hold_frames_;
  return holding_ ? std::span<const double>(last_valid_) : std::span<const double>(zeros_);
}

}  // namespace intentscope::gaze
