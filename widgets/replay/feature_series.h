#pragma once

#include <QList>

#include "engine/study/study.h"
#include "widgets/replay/trial_aoi.h"
#include "widgets/replay/trial_motion.h"
#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {

/// Timeline curves of one trial's features, coloured like the scene objects
/// (pickables solid, placeables dashed, grippers grey). Conversions only.

/// TPA(o) per target of `motion` over `trial`'s frames.
QList<TimelineSeries> tpaSeries(const TrialMotion& motion, const study::Trial& trial,
                                const scene::Scene& scene);
/// P(AOI = o) per AOI of `aoi` over `trial`'s frames.
QList<TimelineSeries> aoiSeries(const TrialAoi& aoi, const study::Trial& trial,
                                const scene::Scene& scene);
/// GS of `hand`: its grasp trigger, 0/1 (the "gs" feature column).
QList<TimelineSeries> gsSeries(const study::Trial& trial, Hand hand);
/// Display style of scene object `id` in the timelines.
TimelineSeries styledSeries(const scene::Scene& scene, const std::string& id);

}  // namespace intentscope::widgets
