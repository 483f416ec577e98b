#include "widgets/replay/feature_series.h"

namespace intentscope::widgets {

TimelineSeries styledSeries(const scene::Scene& scene, const std::string& id) {
  TimelineSeries series;
  series.name = QString::fromStdString(id);
  series.color = QColor(110, 110, 110);
  if (const auto index = scene.IndexOf(id)) {
    const scene::SceneObject& object = scene.object(*index);
    const QColor color(QString::fromStdString(object.color));
    if (object.kind != scene::ObjectKind::kHand && color.isValid()) series.color = color;
    if (object.kind == scene::ObjectKind::kPlaceable) series.style = Qt::DashLine;
    if (object.kind == scene::ObjectKind::kHand) series.style = Qt::DotLine;
  }
  return series;
}

QList<TimelineSeries> tpaSeries(const TrialMotion& motion, const study::Trial& trial,
                                const scene::Scene& scene) {
  QList<TimelineSeries> result;
  if (motion.empty()) return result;
  for (std::size_t k = 0; k < motion.targetIds().size(); ++k) {
    TimelineSeries series = styledSeries(scene, motion.targetIds()[k]);
    series.points.reserve(static_cast<qsizetype>(trial.FrameCount()));
    for (std::size_t f = 0; f < trial.FrameCount(); ++f)
      series.points.append(QPointF(trial.time[f], motion.tpa(k, f)));
    result.append(series);
  }
  return result;
}

QList<TimelineSeries> aoiSeries(const TrialAoi& aoi, const study::Trial& trial,
                                const scene::Scene& scene) {
  QList<TimelineSeries> result;
  if (aoi.empty()) return result;
  for (std::size_t k = 0; k < aoi.aoiIds().size(); ++k) {
    TimelineSeries series = styledSeries(scene, aoi.aoiIds()[k]);
    series.points.reserve(static_cast<qsizetype>(trial.FrameCount()));
    for (std::size_t f = 0; f < trial.FrameCount(); ++f)
      series.points.append(QPointF(trial.time[f], aoi.probability(k, f)));
    result.append(series);
  }
  return result;
}

QList<TimelineSeries> gsSeries(const study::Trial& trial, Hand hand) {
  TimelineSeries series;
  series.name = QStringLiteral("GS %1").arg(QString::fromUtf8(ToString(hand).data()));
  series.color = QColor(40, 40, 40);
  for (std::size_t f = 0; f < trial.FrameCount(); ++f)
    series.points.append(QPointF(trial.time[f], trial.hand(hand, f).trigger ? 1.0 : 0.0));
  return {series};
}

}  // namespace intentscope::widgets
