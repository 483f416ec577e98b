#include "widgets/replay/trial_aoi.h"

#include <algorithm>

#include "engine/gaze/aoi_renderer.h"
#include "engine/gaze/aoi_tracker.h"
#include "engine/gaze/trial_poses.h"

namespace intentscope::widgets {

TrialAoi TrialAoi::compute(const scene::Scene& scene, const study::Trial& trial) {
  gaze::AoiRenderer renderer(scene);
  gaze::TrialPoses poses(scene);
  poses.Bind(trial, &renderer);
  gaze::AoiTracker tracker(&renderer);
  tracker.Reset();
  TrialAoi result;
  result.m_frames = trial.FrameCount();
  result.m_ids = renderer.aoi_ids();
  for (std::size_t k = 0; k < renderer.aoi_count(); ++k)
    result.m_sceneIndex.push_back(renderer.aoi_scene_index(k));
  result.m_values.resize(result.m_frames * result.m_ids.size(), 0.0);
  for (std::size_t f = 0; f < result.m_frames; ++f) {
    poses.Apply(f, &renderer);
    const std::span<const double> values = tracker.Update(trial.time[f], trial.gaze[f]);
    std::copy(values.begin(), values.end(),
              result.m_values.begin() + static_cast<long>(f * result.m_ids.size()));
  }
  return result;
}

std::optional<AoiHighlight> TrialAoi::winnerAt(std::size_t frame) const {
  if (frame >= m_frames || m_ids.empty()) return std::nullopt;
  const double* row = &m_values[frame * m_ids.size()];
  const auto best = static_cast<std::size_t>(std::max_element(row, row + m_ids.size()) - row);
  if (row[best] <= 0.0) return std::nullopt;
  return AoiHighlight{m_sceneIndex[best], row[best]};
}

}  // namespace intentscope::widgets
