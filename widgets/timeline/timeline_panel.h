#pragma once

#include <QHash>
#include <QList>
#include <QWidget>

#include "engine/study/study.h"
#include "widgets/timeline/feature_curves_model.h"
#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {

class LikelihoodModel;
class SegmentModel;
class TimelineLegend;

/// The stacked, synchronized timelines of one trial: AOI per object, TPA per
/// target, GS (the curves of a FeatureCurvesModel), and the per-candidate
/// scores (a LikelihoodModel's) with the threshold line and the
/// predicted-label band. All share the trial's time axis — their plot areas
/// line up to the pixel (each plot gets the extra inset that makes its left
/// and right edge those of the widest) — the labeled segments (drawn under
/// every plot) and one time cursor; a click in any of them emits
/// seekRequested. Each plot has a TimelineLegend at its right; the legends
/// share one width, the widest any of them needs to show every entry.
///
/// Legend groups: feature curves by what they are about (pickables,
/// placeables, hands), score curves by candidate (pick, place, hand-over),
/// each score curve in the colour and line style of its target's AOI curve.
/// The score axis spans the threshold ± R, R the nice number (1, 2, 5 × 10^k)
/// just above the largest |score − threshold|, within [kMinScoreHalfRange,
/// kMaxScoreHalfRange]; curves beyond are drawn at the edge and marked.
class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  enum Plot { kAoi, kTpa, kGs, kLikelihood, kPlotCount };

  static constexpr double kMinScoreHalfRange = 10.0;
  static constexpr double kMaxScoreHalfRange = 100.0;

  /// The models are borrowed and must outlive the panel.
  TimelinePanel(SegmentModel* segments, LikelihoodModel* likelihoods, FeatureCurvesModel* features,
                QWidget* parent = nullptr);

  TimelinePlot* plot(Plot which) const { return m_plots[which]; }
  QList<TimelinePlot*> plots() const { return m_plots; }
  TimelineLegend* legend(Plot which) const { return m_legends[which]; }

  /// The trial whose time range the axes span (nullptr: an empty 0–1 s axis).
  void setTrial(const study::Trial* trial);
  void setCursorTime(double seconds);
  /// Names the hand whose TPA, GS and log-likelihoods are shown in the titles.
  void setShownHand(Hand hand);

 signals:
  void seekRequested(double seconds);

 private:
  void refreshSegments();
  /// The AOI curves (one per scene object) also give the score curves their styles.
  void refreshFeatures(FeatureCurvesModel::Plot which);
  void refreshLikelihoods();
  void evenLegendWidths();
  void alignPlotAreas();

  SegmentModel* m_segments;
  LikelihoodModel* m_likelihoods;
  FeatureCurvesModel* m_features;
  QList<TimelinePlot*> m_plots;
  QList<TimelineLegend*> m_legends;
  QHash<QString, TimelineSeries> m_objectStyles;  ///< by object id, from the AOI curves (no points)
  bool m_aligning = false;
};

}  // namespace intentscope::widgets
