#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/study/study.h"
#include "widgets/sceneview/scene_overlay.h"

namespace intentscope::widgets {

/// The gaze AOI features of one trial (SPEC §4), computed once per trial with
/// the engine's gaze::AoiRenderer (σ = 1°, bounding boxes), gaze::TrialPoses
/// (the recorded poses) and gaze::AoiTracker (the 150 ms invalid-gaze hold),
/// so that seeking is a lookup.
class TrialAoi {
 public:
  TrialAoi() = default;
  /// Throws what the renderer throws (intentscope::InputError).
  static TrialAoi compute(const scene::Scene& scene, const study::Trial& trial);

  bool empty() const { return m_frames == 0; }
  /// Scene ids of the AOIs, in the renderer's AOI order.
  const std::vector<std::string>& aoiIds() const { return m_ids; }
  /// P(AOI = k) at `frame`.
  double probability(std::size_t aoi, std::size_t frame) const {
    return m_values[frame * m_ids.size() + aoi];
  }
  /// The AOI with the highest probability at `frame` (scene index and value),
  /// or nothing when every AOI is 0.
  std::optional<AoiHighlight> winnerAt(std::size_t frame) const;

 private:
  std::size_t m_frames = 0;
  std::vector<std::string> m_ids;
  std::vector<std::size_t> m_sceneIndex;
  std::vector<double> m_values;  ///< frame-major, frames × AOIs
};

}  // namespace intentscope::widgets
