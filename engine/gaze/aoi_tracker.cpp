#include "engine/gaze/aoi_tracker.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/common/input_error.h"

namespace intentscope::gaze {

AoiTracker::AoiTracker(AoiRenderer* renderer, double hold)
    : renderer_(renderer),
      hold_(hold),
      last_valid_(renderer->aoi_count(), 0.0),
      zeros_(renderer->aoi_count(), 0.0) {
  if (!std::isfinite(hold) || hold < 0.0) {
    throw InputError("<aoi options>", 0, 0, "hold",
                     fmt::format("expected a hold time ≥ 0 s, got {}", hold));
  }
}

void AoiTracker::Reset() {
  have_valid_ = false;
  holding_ = false;
  std::fill(last_valid_.begin(), last_valid_.end(), 0.0);
}

std::span<const double> AoiTracker::Update(double time, const study::GazeSample& gaze) {
  if (gaze.valid) {
    const AoiFrame frame = renderer_->Render(gaze.origin, gaze.direction);
    std::copy(frame.probability.begin(), frame.probability.end(), last_valid_.begin());
    have_valid_ = true;
    holding_ = false;
    last_valid_time_ = time;
    return last_valid_;
  }
  holding_ = have_valid_ && time - last_valid_time_ <= hold_;
  return holding_ ? std::span<const double>(last_valid_) : std::span<const double>(zeros_);
}

}  // namespace intentscope::gaze
