#pragma once

#include <array>

#include <QList>
#include <QObject>
#include <QString>

#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {

/// The feature curves of one trial — P(AOI) per object, TPA per target and
/// GS of the shown hand — as ReplaySession converts them from the trial's
/// features (widgets/replay/feature_series.h), for the timelines to draw.
/// A plot without curves shows status(): why there are none.
class FeatureCurvesModel : public QObject {
  Q_OBJECT

 public:
  /// The feature plots, numbered as TimelinePanel's first three.
  enum Plot { kAoi, kTpa, kGs, kPlotCount };

  explicit FeatureCurvesModel(QObject* parent = nullptr);

  /// Replaces one plot's curves and clears status().
  void setCurves(Plot which, QList<TimelineSeries> curves);
  /// Drops every plot's curves; `status` says why there are none.
  void clear(const QString& status = {});

  const QList<TimelineSeries>& curves(Plot which) const { return m_curves[which]; }
  const QString& status() const { return m_status; }

 signals:
  void changed(intentscope::widgets::FeatureCurvesModel::Plot which);

 private:
  std::array<QList<TimelineSeries>, kPlotCount> m_curves;
  QString m_status;
};

}  // namespace intentscope::widgets
