#pragma once

#include <memory>

#include "engine/features/feature_cache.h"
#include "engine/study/study.h"

namespace intentscope::widgets {

/// The open study's feature tables (features::LoadOrComputeStudyFeatures),
/// kept in memory by whichever of the session's trainings and evaluations
/// read or computed them first, for the next one: relabeling changes no
/// feature, so a retrain after an evaluation (or after another training)
/// costs only its fits. Keyed by the study object — it expires with the
/// study, so it is never mistaken for the next one — and by the two feature
/// options the desktop tool varies (TPA or not, AOI geometry). GUI thread
/// only: workers get the tables before they start and hand them back through
/// the event loop.
class FeatureTableMemory {
 public:
  std::shared_ptr<const features::StudyFeatureTables> find(const std::shared_ptr<const study::Study>& study,
                                                           const features::FeatureOptions& options) const {
    const bool same =
        study != nullptr && m_study.lock() == study && m_withTpa == options.with_tpa && m_shapes == options.aoi.shapes;
    if (same && m_tables) ++m_hits;
    return same ? m_tables : nullptr;
  }
  void keep(const std::shared_ptr<const study::Study>& study, const features::FeatureOptions& options,
            std::shared_ptr<const features::StudyFeatureTables> tables) {
    m_study = study;
    m_withTpa = options.with_tpa;
    m_shapes = options.aoi.shapes;
    m_tables = std::move(tables);
  }
  /// How many find() calls returned tables (tests, benchmarks).
  int hits() const { return m_hits; }

 private:
  std::weak_ptr<const study::Study> m_study;
  bool m_withTpa = true;
  gaze::AoiShapes m_shapes = gaze::AoiShapes::kBoundingBoxes;
  std::shared_ptr<const features::StudyFeatureTables> m_tables;
  mutable int m_hits = 0;
};

}  // namespace intentscope::widgets
