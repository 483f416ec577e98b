#include "widgets/replay/trial_features.h"

#include <span>

#include "engine/features/frame_features.h"

namespace intentscope::widgets {
namespace {

QVector3D toQt(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

}  // namespace

std::optional<TrialFeatures> TrialFeatures::compute(const scene::Scene& scene, double frame_rate,
                                                    const study::Trial& trial, const std::atomic<bool>* cancel,
                                                    gaze::AoiShapes shapes) {
  features::CheckStreams(trial);  // InputAt indexes every stream by frame
  features::FeatureOptions options;
  options.aoi.shapes = shapes;
  features::FrameFeatures step(scene, frame_rate, options);
  TrialFeatures result(trial.info.id, step.columns(), shapes);
  const std::size_t frames = trial.FrameCount();
  for (Hand h : kBothHands) {
    result.m_rows[Index(h)].resize(static_cast<Eigen::Index>(frames), step.columns().size());
    Geometry& g = result.m_geometry[Index(h)];
    g.targetIds = step.tpa(h)->target_ids();
    for (const std::string& id : g.targetIds) g.tpaColumn.push_back(step.columns().Find("tpa_" + id).value_or(-1));
    const std::size_t targets = g.targetIds.size();
    g.hasPrediction.assign(frames, 0);
    g.pathValid.assign(frames * targets, 0);
    g.splines.resize(frames * targets * kPoints);
    g.handPaths.resize(frames * kPoints);
  }
  for (const std::string& id : step.columns().aoi_ids()) result.m_aoiSceneIndex.push_back(scene.IndexOf(id));

  step.Reset(trial.object_ids, {true, true});
  for (std::size_t f = 0; f < frames; ++f) {
    if (cancel != nullptr && f % 16 == 0 && cancel->load(std::memory_order_relaxed)) return std::nullopt;
    step.Update(features::InputAt(trial, f));
    for (Hand h : kBothHands) {
      result.m_rows[Index(h)].row(static_cast<Eigen::Index>(f)) = step.row(h);
      const motion::TpaExtractor& extractor = *step.tpa(h);
      if (!extractor.has_prediction()) continue;
      Geometry& g = result.m_geometry[Index(h)];
      const std::size_t targets = g.targetIds.size();
      g.hasPrediction[f] = 1;
      const QVector3D start = toQt(extractor.filter().position());
      const std::span<const motion::TpaTargetPath> paths = extractor.paths();
      const std::span<const double> tpa = extractor.tpa();
      std::size_t best = 0;
      for (std::size_t k = 0; k < targets; ++k) {
        if (tpa[k] > tpa[best]) best = k;
        g.pathValid[f * targets + k] = paths[k].valid ? 1 : 0;
        QVector3D* out = &g.splines[(f * targets + k) * kPoints];
        out[0] = start;
        for (std::size_t j = 0; j < motion::kTpaPoints; ++j) out[j + 1] = toQt(paths[k].spline[j]);
      }
      QVector3D* handOut = &g.handPaths[f * kPoints];
      handOut[0] = start;
      for (std::size_t j = 0; j < motion::kTpaPoints; ++j) handOut[j + 1] = toQt(paths[best].hand[j]);
    }
  }
  return result;
}

std::optional<AoiHighlight> TrialFeatures::aoiWinnerAt(std::size_t frame) const {
  if (frame >= frameCount() || m_columns.aoi_count() == 0) return std::nullopt;
  const Eigen::MatrixXd& rows = m_rows[0];
  const auto f = static_cast<Eigen::Index>(frame);
  int best = 0;
  for (int k = 1; k < m_columns.aoi_count(); ++k)
    if (rows(f, m_columns.aoi_begin() + k) > rows(f, m_columns.aoi_begin() + best)) best = k;
  const double value = rows(f, m_columns.aoi_begin() + best);
  const std::optional<std::size_t> index = m_aoiSceneIndex[static_cast<std::size_t>(best)];
  if (value <= 0.0 || !index) return std::nullopt;
  return AoiHighlight{*index, value};
}

MotionOverlay TrialFeatures::overlayAt(Hand hand, std::size_t frame) const {
  MotionOverlay overlay;
  const Geometry& g = m_geometry[Index(hand)];
  if (frame >= frameCount() || !g.hasPrediction[frame]) return overlay;
  const std::size_t targets = g.targetIds.size();
  const QVector3D* path = &g.handPaths[frame * kPoints];
  overlay.predictedHand.assign(path, path + kPoints);
  for (std::size_t k = 0; k < targets; ++k) {
    if (!g.pathValid[frame * targets + k] || g.tpaColumn[k] < 0) continue;
    const QVector3D* spline = &g.splines[(frame * targets + k) * kPoints];
    const double tpa = m_rows[Index(hand)](static_cast<Eigen::Index>(frame), g.tpaColumn[k]);
    overlay.targets.push_back({g.targetIds[k], {spline, spline + kPoints}, tpa});
  }
  return overlay;
}

}  // namespace intentscope::widgets
