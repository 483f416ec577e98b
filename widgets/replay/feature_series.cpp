#include "widgets/replay/feature_series.h"

#include <QCoreApplication>

namespace intentscope::widgets {
namespace {

QList<QPointF> column(const TrialFeatures& features, Hand hand, int col, const study::Trial& trial) {
  const Eigen::MatrixXd& rows = features.rows(hand);
  QList<QPointF> points;
  points.reserve(static_cast<qsizetype>(rows.rows()));
  for (Eigen::Index f = 0; f < rows.rows() && static_cast<std::size_t>(f) < trial.time.size(); ++f)
    points.append(QPointF(trial.time[static_cast<std::size_t>(f)], rows(f, col)));
  return points;
}

}  // namespace

TimelineSeries styledSeries(const scene::Scene& scene, const std::string& id) {
  TimelineSeries series;
  series.name = QString::fromStdString(id);
  series.color = QColor(110, 110, 110);
  if (const auto index = scene.IndexOf(id)) {
    const scene::SceneObject& object = scene.object(*index);
    const QColor color(QString::fromStdString(object.color));
    if (object.kind != scene::ObjectKind::kHand && color.isValid()) series.color = color;
    if (object.kind == scene::ObjectKind::kPickable) series.kind = TimelineSeries::Kind::kPickable;
    if (object.kind == scene::ObjectKind::kPlaceable) {
      series.style = Qt::DashLine;
      series.kind = TimelineSeries::Kind::kPlaceable;
    }
    if (object.kind == scene::ObjectKind::kHand) {
      // The grippers share one scene colour; the two curves must still differ.
      const bool left = object.hand == Hand::kLeft;
      series.kind = TimelineSeries::Kind::kHand;
      series.style = left ? Qt::DotLine : Qt::DashDotLine;
      series.color = left ? QColor(40, 40, 40) : QColor(130, 130, 130);
      series.label = left ? QCoreApplication::translate("FeatureSeries", "left")
                          : QCoreApplication::translate("FeatureSeries", "right");
    }
  }
  return series;
}

QList<TimelineSeries> aoiSeries(const TrialFeatures& features, const study::Trial& trial, const scene::Scene& scene) {
  QList<TimelineSeries> result;
  const features::FeatureColumns& columns = features.columns();
  for (int k = 0; k < columns.aoi_count(); ++k) {
    TimelineSeries series = styledSeries(scene, columns.aoi_ids()[static_cast<std::size_t>(k)]);
    series.points = column(features, Hand::kLeft, columns.aoi_begin() + k, trial);
    result.append(series);
  }
  return result;
}

QList<TimelineSeries> tpaSeries(const TrialFeatures& features, Hand hand, const study::Trial& trial,
                                const scene::Scene& scene) {
  QList<TimelineSeries> result;
  const features::FeatureColumns& columns = features.columns();
  const auto own = scene.HandIndex(hand);
  for (int k = 0; k < columns.tpa_count(); ++k) {
    const std::string& id = columns.tpa_ids()[static_cast<std::size_t>(k)];
    if (own && scene.object(*own).id == id) continue;
    TimelineSeries series = styledSeries(scene, id);
    series.points = column(features, hand, columns.tpa_begin() + k, trial);
    result.append(series);
  }
  return result;
}

QList<TimelineSeries> gsSeries(const TrialFeatures& features, Hand hand, const study::Trial& trial) {
  TimelineSeries series;
  series.name = hand == Hand::kLeft ? QCoreApplication::translate("FeatureSeries", "GS left")
                                    : QCoreApplication::translate("FeatureSeries", "GS right");
  series.color = QColor(40, 40, 40);
  series.points = column(features, hand, features::FeatureColumns::kGsColumn, trial);
  return {series};
}

}  // namespace intentscope::widgets
