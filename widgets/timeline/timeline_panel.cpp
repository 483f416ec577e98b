#include "widgets/timeline/timeline_panel.h"

#include <cmath>

#include <QSplitter>
#include <QVBoxLayout>

#include "widgets/playback/trial_time.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/segment_model.h"

namespace intentscope::widgets {
namespace {

const QColor kPickColor(31, 119, 180);
const QColor kPlaceColor(255, 127, 14);

/// A qualitative palette for candidates without a scene colour.
QColor candidateColor(int index) {
  static const QColor palette[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                                   QColor(214, 39, 40),  QColor(148, 103, 189), QColor(140, 86, 75),
                                   QColor(227, 119, 194), QColor(127, 127, 127), QColor(188, 189, 34),
                                   QColor(23, 190, 207)};
  return palette[index % 10];
}

}  // namespace

TimelinePanel::TimelinePanel(SegmentModel* segments, LikelihoodModel* likelihoods, QWidget* parent)
    : QWidget(parent), m_segments(segments), m_likelihoods(likelihoods) {
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->setObjectName("timelineSplitter");
  const QString titles[kPlotCount] = {tr("AOI per object"), tr("TPA per target"),
                                      tr("GS (grasp state)"), tr("Score per candidate")};
  const char* names[kPlotCount] = {"aoiPlot", "tpaPlot", "gsPlot", "likelihoodPlot"};
  for (int i = 0; i < kPlotCount; ++i) {
    auto* plot = new TimelinePlot(titles[i], splitter);
    plot->setObjectName(names[i]);
    connect(plot, &TimelinePlot::seekRequested, this, &TimelinePanel::seekRequested);
    m_plots.append(plot);
  }
  m_plots[kAoi]->setValueRange(0.0, 1.0, tr("P(AOI)"));
  m_plots[kTpa]->setValueRange(0.0, 1.0, tr("TPA"));
  m_plots[kGs]->setValueRange(-0.05, 1.05, tr("GS"));
  m_plots[kLikelihood]->setValueRange(-50.0, 10.0, tr("score"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  connect(segments, &QAbstractItemModel::modelReset, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::dataChanged, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::rowsInserted, this, &TimelinePanel::refreshSegments);
  connect(segments, &QAbstractItemModel::rowsRemoved, this, &TimelinePanel::refreshSegments);
  connect(likelihoods, &LikelihoodModel::changed, this, &TimelinePanel::refreshLikelihoods);
  refreshLikelihoods();
}

void TimelinePanel::setTrial(const study::Trial* trial) {
  const double start = trial != nullptr ? trialStart(*trial) : 0.0;
  const double end = trial != nullptr ? trialEnd(*trial) : 1.0;
  for (TimelinePlot* plot : m_plots) plot->setTimeRange(start, end);
  setCursorTime(start);
}

void TimelinePanel::setFeatureSeries(Plot which, const QList<TimelineSeries>& series,
                                     const QString& placeholder) {
  m_plots[which]->setPlaceholder(placeholder);
  m_plots[which]->setSeries(series);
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
    bands.append({s.start, s.end, s.phase == study::Phase::kPick ? kPickColor : kPlaceColor,
                  QStringLiteral("%1 %2 %3")
                      .arg(QString::fromUtf8(study::ToString(s.phase).data()),
                           QString::fromStdString(s.target),
                           s.hand == Hand::kLeft ? QStringLiteral("L") : QStringLiteral("R"))});
  }
  for (TimelinePlot* plot : m_plots) plot->setSegments(bands);
}

void TimelinePanel::refreshLikelihoods() {
  TimelinePlot* plot = m_plots[kLikelihood];
  plot->setThreshold(m_likelihoods->threshold());
  QList<TimelineSeries> series;
  const std::vector<double>& times = m_likelihoods->times();
  double low = m_likelihoods->threshold() - 10.0, high = m_likelihoods->threshold() + 10.0;
  for (int c = 0; c < m_likelihoods->candidates().size(); ++c) {
    TimelineSeries curve{m_likelihoods->candidates()[c], candidateColor(c), {}};
    const std::vector<double>& score = m_likelihoods->scores()[static_cast<std::size_t>(c)];
    for (std::size_t i = 0; i < times.size() && i < score.size(); ++i) {
      if (!std::isfinite(score[i])) continue;
      curve.points.append(QPointF(times[i], score[i]));
      low = std::min(low, score[i]);
      high = std::max(high, score[i]);
    }
    series.append(curve);
  }
  plot->setValueRange(std::max(low, m_likelihoods->threshold() - 200.0), high, tr("score"));
  const QString status = m_likelihoods->status().isEmpty() ? tr("no intention model loaded") : m_likelihoods->status();
  plot->setPlaceholder(m_likelihoods->isEmpty() ? tr("%1 (threshold %2 shown)").arg(status).arg(m_likelihoods->threshold())
                                                : QString());
  plot->setSeries(series);

  // The predicted-label band: one stretch per run of equal predictions.
  QList<TimelineBand> band;
  const std::vector<int>& predicted = m_likelihoods->predicted();
  for (std::size_t i = 0; i < predicted.size() && i < times.size();) {
    std::size_t j = i;
    while (j + 1 < predicted.size() && j + 1 < times.size() && predicted[j + 1] == predicted[i]) ++j;
    if (predicted[i] >= 0) {
      const double end = j + 1 < times.size() ? times[j + 1] : times[j];
      band.append({times[i], end, candidateColor(predicted[i]),
                   m_likelihoods->candidates().value(predicted[i])});
    }
    i = j + 1;
  }
  plot->setPredictionBand(band);
}

}  // namespace intentscope::widgets
