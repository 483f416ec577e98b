#include "widgets/timeline/feature_curves_model.h"

namespace intentscope::widgets {

FeatureCurvesModel::FeatureCurvesModel(QObject* parent) : QObject(parent) {}

void FeatureCurvesModel::setCurves(Plot which, QList<TimelineSeries> curves) {
  m_curves[which] = std::move(curves);
  m_status.clear();
  emit changed(which);
}

void FeatureCurvesModel::clear(const QString& status) {
  m_status = status;
  for (int p = 0; p < kPlotCount; ++p) {
    m_curves[p].clear();
    emit changed(static_cast<Plot>(p));
  }
}

}  // namespace intentscope::widgets
