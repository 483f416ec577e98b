#pragma once

#include <QList>
#include <QWidget>

#include "engine/study/study.h"
#include "widgets/timeline/timeline_plot.h"

namespace intentscope::widgets {

class LikelihoodModel;
class SegmentModel;

/// The stacked, synchronized timelines of one trial: AOI per object, TPA per
/// target, GS, and the per-candidate log-likelihoods with the threshold line
/// and the predicted-label band. All share the trial's time axis, the
/// labeled segments (drawn under every plot) and one time cursor; a click in
/// any of them emits seekRequested.
class TimelinePanel : public QWidget {
  Q_OBJECT

 public:
  enum Plot { kAoi, kTpa, kGs, kLikelihood, kPlotCount };

  TimelinePanel(SegmentModel* segments, LikelihoodModel* likelihoods, QWidget* parent = nullptr);

  TimelinePlot* plot(Plot which) const { return m_plots[which]; }
  QList<TimelinePlot*> plots() const { return m_plots; }

  /// The trial whose time range the axes span (nullptr: an empty 0–1 s axis).
  void setTrial(const study::Trial* trial);
  /// Curves of the feature plots; an empty list shows `placeholder` instead.
  void setFeatureSeries(Plot which, const QList<TimelineSeries>& series,
                        const QString& placeholder = {});
  void setCursorTime(double seconds);
  /// Names the hand whose TPA, GS and log-likelihoods are shown in the titles.
  void setShownHand(Hand hand);

 signals:
  void seekRequested(double seconds);

 private:
  void refreshSegments();
  void refreshLikelihoods();

  SegmentModel* m_segments;
  LikelihoodModel* m_likelihoods;
  QList<TimelinePlot*> m_plots;
};

}  // namespace intentscope::widgets
