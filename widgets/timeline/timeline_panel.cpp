#include "widgets/timeline/timeline_panel.h"

#include <algorithm>
#include <cmath>

#include <QHBoxLayout>
#include <QLocale>
#include <QSplitter>
#include <QVBoxLayout>

#include "widgets/playback/trial_time.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_colors.h"
#include "widgets/timeline/segment_model.h"
#include "widgets/timeline/timeline_legend.h"
#include "widgets/timeline/timeline_ticks.h"

namespace intentscope::widgets {
namespace {

/// A qualitative palette for candidates whose target has no AOI curve.
QColor candidateColor(int index) {
  static const QColor palette[] = {
      QColor(31, 119, 180), QColor(255, 127, 14),  QColor(44, 160, 44),   QColor(214, 39, 40),  QColor(148, 103, 189),
      QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34), QColor(23, 190, 207)};
  return palette[index % 10];
}

/// The fill of a predicted stretch: solid for a solid (pick) curve, dotted for dashed and dotted ones.
Qt::BrushStyle bandPattern(Qt::PenStyle style) {
  switch (style) {
    case Qt::DashLine:
      return Qt::Dense4Pattern;
    case Qt::DotLine:
    case Qt::DashDotLine:
      return Qt::Dense6Pattern;
    default:
      return Qt::SolidPattern;
  }
}

}  // namespace

static_assert(int{FeatureCurvesModel::kAoi} == int{TimelinePanel::kAoi} &&
              int{FeatureCurvesModel::kTpa} == int{TimelinePanel::kTpa} &&
              int{FeatureCurvesModel::kGs} == int{TimelinePanel::kGs});

TimelinePanel::TimelinePanel(SegmentModel* segments, LikelihoodModel* likelihoods, FeatureCurvesModel* features,
                             QWidget* parent)
    : QWidget(parent), m_segments(segments), m_likelihoods(likelihoods), m_features(features) {
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->setObjectName("timelineSplitter");
  splitter->setChildrenCollapsible(false);
  const QString titles[kPlotCount] = {tr("AOI per object"), tr("TPA per target"), tr("GS (grasp state)"),
                                      tr("Score per candidate")};
  const char* names[kPlotCount] = {"aoiPlot", "tpaPlot", "gsPlot", "likelihoodPlot"};
  for (int i = 0; i < kPlotCount; ++i) {
    auto* row = new QWidget(splitter);
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    rowLayout->setSpacing(0);
    auto* plot = new TimelinePlot(titles[i], row);
    plot->setObjectName(names[i]);
    plot->setTimeAxisTitleVisible(i == kPlotCount - 1);  // one shared time axis title, at the bottom
    auto* legend = new TimelineLegend(plot, row);
    legend->setObjectName(QString::fromLatin1(names[i]) + QStringLiteral("Legend"));
    rowLayout->addWidget(plot, 1);
    rowLayout->addWidget(legend, 0);
    connect(plot, &TimelinePlot::seekRequested, this, &TimelinePanel::seekRequested);
    connect(plot, &TimelinePlot::plotAreaChanged, this, &TimelinePanel::alignPlotAreas);
    connect(legend, &TimelineLegend::requiredWidthChanged, this, &TimelinePanel::evenLegendWidths);
    m_plots.append(plot);
    m_legends.append(legend);
  }
  m_plots[kAoi]->setValueRange(0.0, 1.0, tr("P(AOI)"));
  m_plots[kTpa]->setValueRange(0.0, 1.0, tr("TPA"));
  m_plots[kGs]->setValueRange(-0.05, 1.05, tr("GS"));
  m_plots[kLikelihood]->reservePredictionBand(true);
  m_plots[kLikelihood]->setClipToValueRange(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  connect(segments, &QAbstractItemModel::modelReset, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::dataChanged, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::rowsInserted, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::rowsRemoved, this, &TimelinePanel::refreshSegments);
  connect(features, &FeatureCurvesModel::changed, this, &TimelinePanel::refreshFeatures);
  connect(likelihoods, &LikelihoodModel::changed, this, &TimelinePanel::refreshLikelihoods);
  // Only what the model already holds: an empty plot is already drawn empty.
  for (int p = 0; p < FeatureCurvesModel::kPlotCount; ++p) {
    const auto plot = static_cast<FeatureCurvesModel::Plot>(p);
    if (!features->curves(plot).isEmpty() || !features->status().isEmpty()) refreshFeatures(plot);
  }
  refreshLikelihoods();
  evenLegendWidths();
}

void TimelinePanel::setTrial(const study::Trial* trial) {
  const double start = trial != nullptr ? trialStart(*trial) : 0.0;
  const double end = trial != nullptr ? trialEnd(*trial) : 1.0;
  for (TimelinePlot* plot : m_plots) plot->setTimeRange(start, end);
  setCursorTime(start);
}

void TimelinePanel::refreshFeatures(FeatureCurvesModel::Plot which) {
  const QList<TimelineSeries>& series = m_features->curves(which);
  QList<TimelineSeries> grouped = series;
  for (TimelineSeries& s : grouped) {
    if (!s.group.isEmpty()) continue;
    switch (s.kind) {
      case TimelineSeries::Kind::kPickable:
        s.group = tr("pickables");
        break;
      case TimelineSeries::Kind::kPlaceable:
        s.group = tr("placeables");
        break;
      case TimelineSeries::Kind::kHand:
        s.group = tr("hands");
        break;
      case TimelineSeries::Kind::kOther:
        break;
    }
  }
  m_plots[which]->setPlaceholder(series.isEmpty() ? m_features->status() : QString());
  m_plots[which]->setSeries(grouped);
  if (which == FeatureCurvesModel::kAoi && !series.isEmpty()) {
    QHash<QString, TimelineSeries> styles;
    for (TimelineSeries s : series) {
      s.points.clear();
      styles.insert(s.name, s);
    }
    const bool changed = styles.size() != m_objectStyles.size() ||
                         std::any_of(styles.begin(), styles.end(), [&](const TimelineSeries& s) {
                           const auto old = m_objectStyles.constFind(s.name);
                           return old == m_objectStyles.constEnd() || old->color != s.color || old->style != s.style ||
                                  old->kind != s.kind || old->label != s.label;
                         });
    m_objectStyles = styles;
    if (changed) refreshLikelihoods();
  }
}

void TimelinePanel::setShownHand(Hand hand) {
  const QString name = hand == Hand::kLeft ? tr("left hand") : tr("right hand");
  m_plots[kTpa]->setTitle(tr("TPA per target — %1").arg(name));
  m_plots[kGs]->setTitle(tr("GS (grasp state) — %1").arg(name));
  m_plots[kLikelihood]->setTitle(tr("Score per candidate — %1").arg(name));
}

void TimelinePanel::setCursorTime(double seconds) {
  for (TimelinePlot* plot : m_plots) plot->setCursorTime(seconds);
}

void TimelinePanel::refreshSegments() {
  QList<TimelineBand> bands;
  for (int row = 0; row < m_segments->rowCount(); ++row) {
    const study::Segment& s = m_segments->segment(row);
    const QString target = QString::fromStdString(s.target);
    const QString hand = s.hand == Hand::kLeft ? QStringLiteral("L") : QStringLiteral("R");
    const bool pick = s.phase == study::Phase::kPick;
    bands.append({s.start, s.end, segmentColor(s.phase),
                  pick ? tr("pick %1 %2", "segment: target, L/R hand").arg(target, hand)
                       : tr("place %1 %2", "segment: target, L/R hand").arg(target, hand),
                  Qt::SolidPattern, QStringLiteral("%1 %2").arg(target, hand)});
  }
  for (TimelinePlot* plot : m_plots) plot->setSegments(bands);
}

void TimelinePanel::refreshLikelihoods() {
  TimelinePlot* plot = m_plots[kLikelihood];
  const double threshold = m_likelihoods->threshold();
  plot->setThreshold(threshold);
  QList<TimelineSeries> series;
  const std::vector<double>& times = m_likelihoods->times();
  double deviation = 0.0;
  for (int c = 0; c < m_likelihoods->candidates().size(); ++c) {
    const QString& candidate = m_likelihoods->candidates()[c];
    const qsizetype space = candidate.indexOf(QLatin1Char(' '));
    const QString phase = candidate.left(space), target = candidate.mid(space + 1);
    TimelineSeries curve;
    if (const auto style = m_objectStyles.find(target); style != m_objectStyles.end()) {
      curve = *style;
    } else {
      curve.color = candidateColor(c);
      curve.style = phase == QLatin1String("pick") ? Qt::SolidLine : Qt::DashLine;
    }
    curve.name = candidate;
    if (curve.label.isEmpty()) curve.label = target;
    curve.group = phase == QLatin1String("pick")              ? tr("pick")
                  : curve.kind == TimelineSeries::Kind::kHand ? tr("hand-over")
                                                              : tr("place");
    const std::vector<double>& score = m_likelihoods->scores()[static_cast<std::size_t>(c)];
    for (std::size_t i = 0; i < times.size() && i < score.size(); ++i) {
      if (!std::isfinite(score[i])) continue;
      curve.points.append(QPointF(times[i], score[i]));
      deviation = std::max(deviation, std::abs(score[i] - threshold));
    }
    series.append(curve);
  }
  // Around the threshold, where the decisions are: a symmetric range, not
  // the scores' extremes (−10⁶ … 4000), which would flatten every curve.
  const double half = std::clamp(niceCeil(deviation), kMinScoreHalfRange, kMaxScoreHalfRange);
  plot->setValueRange(threshold - half, threshold + half, tr("score"), threshold);
  const QString status = m_likelihoods->status().isEmpty() ? tr("no intention model loaded") : m_likelihoods->status();
  plot->setPlaceholder(m_likelihoods->isEmpty()
                           ? tr("%1\nThe line marks the threshold, %2.").arg(status, QLocale().toString(threshold))
                           : QString());
  plot->setSeries(series);

  // The predicted-label band: one stretch per run of equal predictions.
  QList<TimelineBand> band;
  const std::vector<int>& predicted = m_likelihoods->predicted();
  for (std::size_t i = 0; i < predicted.size() && i < times.size();) {
    std::size_t j = i;
    while (j + 1 < predicted.size() && j + 1 < times.size() && predicted[j + 1] == predicted[i]) ++j;
    if (predicted[i] >= 0 && predicted[i] < series.size()) {
      const TimelineSeries& winner = series[predicted[i]];
      const double end = j + 1 < times.size() ? times[j + 1] : times[j];
      band.append({times[i], end, winner.color, winner.name, bandPattern(winner.style), QString()});
    }
    i = j + 1;
  }
  plot->setPredictionBand(band);
}

void TimelinePanel::evenLegendWidths() {
  int width = 0;
  for (TimelineLegend* legend : m_legends) width = std::max(width, legend->requiredWidth(legend->height()));
  for (TimelineLegend* legend : m_legends)
    if (legend->width() != width || legend->minimumWidth() != width) legend->setFixedWidth(width);
}

void TimelinePanel::alignPlotAreas() {
  // A plot whose insets changed has not been laid out with them yet; its
  // plot area would be measured against the wrong insets.
  if (m_aligning || std::any_of(m_plots.begin(), m_plots.end(), [](TimelinePlot* p) { return p->isLayoutPending(); }))
    return;
  m_aligning = true;
  // What each plot's decorations take without the extra insets; every plot
  // then gets the widest left and right, rounded up to whole pixels.
  QList<qreal> left, right;
  qreal targetLeft = 0.0, targetRight = 0.0;
  for (TimelinePlot* plot : m_plots) {
    const QRectF area = plot->plotAreaInViewport();
    left.append(area.left() - plot->extraLeftInset());
    right.append(plot->viewport()->width() - area.right() - plot->extraRightInset());
    if (area.width() > 1.0) {
      targetLeft = std::max(targetLeft, left.back());
      targetRight = std::max(targetRight, right.back());
    }
  }
  targetLeft = std::ceil(targetLeft - 1e-6);
  targetRight = std::ceil(targetRight - 1e-6);
  for (int i = 0; i < m_plots.size(); ++i)
    if (m_plots[i]->plotAreaInViewport().width() > 1.0)
      m_plots[i]->setExtraInsets(std::max(0.0, targetLeft - left[i]), std::max(0.0, targetRight - right[i]));
  m_aligning = false;
}

}  // namespace intentscope::widgets
