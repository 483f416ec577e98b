#pragma once

#include <QList>

#include "engine/study/study.h"
#include "widgets/replay/trial_features.h"
#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {

/// Timeline curves of one trial's feature rows (TrialFeatures), coloured like
/// the scene objects (pickables solid, placeables dashed; the left gripper
/// dotted dark grey, the right one dash-dotted light grey).
/// Conversions only: every point is a cell of the engine's feature table.

/// P(AOI = o) for every AOI column (the same for both hands).
QList<TimelineSeries> aoiSeries(const TrialFeatures& features, const study::Trial& trial, const scene::Scene& scene);
/// TPA(o) of `hand` for every target (its own gripper, never a target, left out).
QList<TimelineSeries> tpaSeries(const TrialFeatures& features, Hand hand, const study::Trial& trial,
                                const scene::Scene& scene);
/// GS of `hand`: the "gs" column, 0/1.
QList<TimelineSeries> gsSeries(const TrialFeatures& features, Hand hand, const study::Trial& trial);
/// Display style of scene object `id` in the timelines.
TimelineSeries styledSeries(const scene::Scene& scene, const std::string& id);

}  // namespace intentscope::widgets
