#include "widgets/analysis/analysis_panel.h"

#include <algorithm>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolTip>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "engine/eval/report.h"
#include "widgets/analysis/compare_panel.h"
#include "widgets/analysis/figure_view.h"

namespace intentscope::widgets {
namespace {

enum SampleColumn { kWhere, kSpan, kFrames, kScore, kColumnCount };
enum SampleRole { kTrialRole = Qt::UserRole + 1, kTimeRole, kHandRole };

QString handName(Hand hand) { return hand == Hand::kLeft ? AnalysisPanel::tr("left") : AnalysisPanel::tr("right"); }

/// A page with the given figures stacked (each gets what the page has).
QWidget* page(QWidget* parent) {
  auto* w = new QWidget(parent);
  auto* layout = new QVBoxLayout(w);
  layout->setContentsMargins(2, 2, 2, 2);
  return w;
}

}  // namespace

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent) {
  m_banner = new QLabel(this);
  m_banner->setObjectName("analysisBanner");
  m_banner->setWordWrap(true);
  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName("analysisTabs");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_banner);
  layout->addWidget(m_tabs, 1);

  // Confusion matrix: the figure beside the samples of the clicked cell.
  auto* confusion = new QSplitter(Qt::Horizontal, m_tabs);
  confusion->setObjectName("confusionSplitter");
  FigureView* matrix = addFigure(nullptr, QStringLiteral("confusion_matrix"));
  confusion->addWidget(matrix);
  auto* right = new QWidget(confusion);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(2, 2, 2, 2);
  m_cellTitle =
      new QLabel(tr("Click a cell to list the samples behind it; double-click a sample to replay it."), right);
  m_cellTitle->setWordWrap(true);
  m_samples = new QTreeWidget(right);
  m_samples->setObjectName("confusionSamples");
  m_samples->setColumnCount(kColumnCount);
  m_samples->setHeaderLabels({tr("Trial / hand"), tr("Time span [s]"), tr("Frames"), tr("Best score")});
  m_samples->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  rightLayout->addWidget(m_cellTitle);
  rightLayout->addWidget(m_samples, 1);
  confusion->addWidget(right);
  confusion->setStretchFactor(0, 3);
  confusion->setStretchFactor(1, 2);
  m_tabs->addTab(confusion, tr("Confusion matrix"));
  connect(matrix, &FigureView::hovered, this, [this](const QString& id, QPoint global) {
    const QStringList parts = id.split(QLatin1Char('-'));
    if (parts.size() != 3 || parts[1].toUInt() >= m_rows.size()) return;
    QToolTip::showText(global, cellText(m_rows[parts[1].toUInt()], parts[2].toInt()), this);
  });
  connect(matrix, &FigureView::clicked, this, [this](const QString& id) {
    const QStringList parts = id.split(QLatin1Char('-'));
    if (parts.size() == 3 && parts[1].toUInt() < m_rows.size()) showCell(m_rows[parts[1].toUInt()], parts[2].toInt());
  });
  // Activation: a double click (or Enter; a single click where the style says so).
  connect(m_samples, &QTreeWidget::itemActivated, this, &AnalysisPanel::sampleActivated);

  QWidget* perClass = page(m_tabs);
  addFigure(perClass, QStringLiteral("per_class_f1"));
  addFigure(perClass, QStringLiteral("per_class_predictability"));
  m_tabs->addTab(perClass, tr("Per class"));
  QWidget* window = page(m_tabs);
  addFigure(window, QStringLiteral("window_size"));
  m_tabs->addTab(window, tr("Window size"));
  QWidget* earliness = page(m_tabs);
  addFigure(earliness, QStringLiteral("earliness_pick"));
  addFigure(earliness, QStringLiteral("earliness_place"));
  m_tabs->addTab(earliness, tr("Earliness"));
  QWidget* ablation = page(m_tabs);
  // The two bar charts are wide and short (two columns): side by side they
  // leave the table room below.
  auto* ablationFigures = new QWidget(ablation);
  (new QHBoxLayout(ablationFigures))->setContentsMargins(0, 0, 0, 0);
  addFigure(ablationFigures, QStringLiteral("ablation_f1"));
  addFigure(ablationFigures, QStringLiteral("ablation_predictability"));
  ablation->layout()->addWidget(ablationFigures);
  m_ablation = new QTableWidget(ablation);
  m_ablation->setObjectName("ablationTable");
  m_ablation->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_ablation->verticalHeader()->hide();
  ablation->layout()->addWidget(m_ablation);
  m_tabs->addTab(ablation, tr("Ablation"));
  QWidget* handover = page(m_tabs);
  m_handover = new QLabel(handover);
  m_handover->setObjectName("handoverSummary");
  m_handover->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  m_handover->setWordWrap(true);
  m_handover->setTextInteractionFlags(Qt::TextSelectableByMouse);
  handover->layout()->addWidget(m_handover);
  m_tabs->addTab(handover, tr("Hand-over"));
  m_compare = new ComparePanel(m_tabs);
  m_compare->setObjectName("comparePanel");
  m_tabs->addTab(m_compare, tr("Compare"));
  setReport(nullptr);
}

FigureView* AnalysisPanel::addFigure(QWidget* parent, const QString& name) {
  auto* view = new FigureView(parent);
  view->setObjectName(name);
  if (parent != nullptr) parent->layout()->addWidget(view);
  m_figures.insert(name, view);
  return view;
}

void AnalysisPanel::setReport(std::shared_ptr<const eval::Report> report) {
  m_report = std::move(report);
  m_stale = false;
  m_samples->clear();
  // The evaluation's tabs; Compare stands on its own.
  for (int t = 0; t < m_tabs->count(); ++t)
    if (m_tabs->widget(t) != m_compare) m_tabs->setTabEnabled(t, m_report != nullptr);
  if (!m_report) {
    m_banner->setText(tr("No evaluation yet: Analysis → Evaluate Study…"));
    return;
  }
  const eval::Report& r = *m_report;
  m_banner->setText(tr("%1: %2 participants, %3 trials, %4 segments; Δt %5 s, %6 rule; evaluated in %7 s")
                        .arg(QString::fromStdString(r.study))
                        .arg(r.participants)
                        .arg(r.trials)
                        .arg(r.segments)
                        .arg(QLocale().toString(r.window_s, 'f', 2),
                             QString::fromUtf8(intent::ToString(r.scoring).data()),
                             QLocale().toString(r.seconds, 'f', 1)));
  m_rows = eval::ConfusionRows(r);
  for (const eval::NamedChart& chart : eval::ReportCharts(r))
    if (FigureView* view = m_figures.value(QString::fromStdString(chart.name))) view->setChart(chart);
  QStringList cells;
  for (std::size_t row = 0; row < m_rows.size(); ++row)
    for (std::size_t col = 0; col < r.class_labels.size(); ++col)
      cells << QStringLiteral("cell-%1-%2").arg(row).arg(col);
  m_figures.value(QStringLiteral("confusion_matrix"))->setHitIds(cells);
  m_tabs->setTabEnabled(m_tabs->indexOf(m_figures.value(QStringLiteral("window_size"))->parentWidget()),
                        !r.window_sweep.empty());
  fillAblation();
  fillHandover();
}

QList<FigureSource> AnalysisPanel::figureSources(int* current) const {
  QList<FigureSource> sources;
  if (current != nullptr) *current = -1;
  for (int t = 0; t < m_tabs->count(); ++t) {
    if (!m_tabs->isTabEnabled(t)) continue;
    QList<FigureView*> views = m_tabs->widget(t)->findChildren<FigureView*>();
    std::stable_sort(views.begin(), views.end(), [](const FigureView* a, const FigureView* b) {
      return a->mapToGlobal(QPoint()).y() < b->mapToGlobal(QPoint()).y();
    });
    for (const FigureView* view : views) {
      if (view->svg().empty()) continue;
      if (current != nullptr && *current < 0 && t == m_tabs->currentIndex())
        *current = static_cast<int>(sources.size());
      FigureSource source = view->source();
      source.title = tr("Analysis: %1").arg(source.title);
      sources << source;
    }
  }
  return sources;
}

void AnalysisPanel::setStale(const QString& why) {
  if (!m_report || m_stale) return;
  m_stale = true;
  m_banner->setText(
      tr("<b>Stale:</b> %1 — evaluate again for current results. %2").arg(why.toHtmlEscaped(), m_banner->text()));
}

QString AnalysisPanel::cellText(int truth, int predicted) const {
  if (!m_report) return {};
  const eval::Report& r = *m_report;
  const double count = r.confusion_counts(truth, predicted);
  const double row = r.confusion_counts.row(truth).sum();
  const QLocale locale;
  return tr("true %1 → predicted %2: %3 samples, %4 % of the predicted samples of %1")
      .arg(QString::fromStdString(r.class_labels[static_cast<std::size_t>(truth)]),
           QString::fromStdString(r.class_labels[static_cast<std::size_t>(predicted)]), locale.toString(count, 'f', 0),
           locale.toString(row > 0 ? 100.0 * count / row : 0.0, 'f', 1));
}

void AnalysisPanel::showCell(int truth, int predicted) {
  m_samples->clear();
  if (!m_report) return;
  const eval::Report& r = *m_report;
  m_cellTitle->setText(cellText(truth, predicted));
  // Consecutive frames of one trial and hand make one span.
  const QLocale locale;
  QTreeWidgetItem* trialItem = nullptr;
  int trialOf = -1;
  for (std::size_t i = 0; i < r.samples.size();) {
    const eval::SampleOutcome& s = r.samples[i];
    if (s.truth != truth || s.predicted != predicted) {
      ++i;
      continue;
    }
    std::size_t j = i;
    double best = s.score;
    while (j + 1 < r.samples.size() && r.samples[j + 1].trial == s.trial && r.samples[j + 1].hand == s.hand &&
           r.samples[j + 1].frame == r.samples[j].frame + 1 && r.samples[j + 1].truth == truth &&
           r.samples[j + 1].predicted == predicted) {
      best = std::max(best, r.samples[++j].score);
    }
    if (s.trial != trialOf) {
      trialOf = s.trial;
      trialItem =
          new QTreeWidgetItem(m_samples, {QString::fromStdString(r.trial_ids[static_cast<std::size_t>(s.trial)])});
      trialItem->setData(kWhere, kTrialRole, trialItem->text(kWhere));
      trialItem->setData(kWhere, kTimeRole, s.time);
      trialItem->setData(kWhere, kHandRole, Index(s.hand));
    }
    auto* span = new QTreeWidgetItem(
        trialItem,
        {handName(s.hand),
         QStringLiteral("%1 – %2").arg(locale.toString(s.time, 'f', 3), locale.toString(r.samples[j].time, 'f', 3)),
         locale.toString(static_cast<int>(j - i + 1)), locale.toString(best, 'f', 1)});
    span->setData(kWhere, kTrialRole, trialItem->text(kWhere));
    span->setData(kWhere, kTimeRole, s.time);
    span->setData(kWhere, kHandRole, Index(s.hand));
    span->setTextAlignment(kFrames, Qt::AlignRight);
    span->setTextAlignment(kScore, Qt::AlignRight);
    i = j + 1;
  }
  for (int t = 0; t < m_samples->topLevelItemCount(); ++t) {
    QTreeWidgetItem* item = m_samples->topLevelItem(t);
    int frames = 0;
    for (int c = 0; c < item->childCount(); ++c)
      frames += item->child(c)->text(kFrames).remove(QLocale().groupSeparator()).toInt();
    item->setText(kFrames, locale.toString(frames));
    item->setTextAlignment(kFrames, Qt::AlignRight);
  }
  m_samples->expandToDepth(0);
}

void AnalysisPanel::sampleActivated(QTreeWidgetItem* item) {
  if (item == nullptr || item->data(kWhere, kTrialRole).toString().isEmpty()) return;
  emit jumpRequested(item->data(kWhere, kTrialRole).toString(), item->data(kWhere, kTimeRole).toDouble(),
                     item->data(kWhere, kHandRole).toInt() == 0 ? Hand::kLeft : Hand::kRight);
}

void AnalysisPanel::fillAblation() {
  const eval::Report& r = *m_report;
  const QStringList headers = {tr("Features"), tr("Validation"),  tr("F1 likelihood"),     tr("Pred. likelihood"),
                               tr("F1 ratio"), tr("Pred. ratio"), tr("Pick↔place (ratio)")};
  m_ablation->clear();
  m_ablation->setColumnCount(static_cast<int>(headers.size()));
  m_ablation->setHorizontalHeaderLabels(headers);
  const auto& plain = r.rules[eval::RuleIndex(intent::Scoring::kLikelihood)].ablation;
  const auto& ratio = r.rules[eval::RuleIndex(intent::Scoring::kLikelihoodRatio)].ablation;
  m_ablation->setRowCount(static_cast<int>(ratio.size()));
  const QLocale locale;
  const auto pct = [&](double v) { return locale.toString(100.0 * v, 'f', 1); };
  for (std::size_t i = 0; i < ratio.size() && i < plain.size(); ++i) {
    const QStringList cells = {QString::fromUtf8(intent::ToString(ratio[i].features).data()),
                               QString::fromStdString(ratio[i].validation),
                               pct(plain[i].f1),
                               pct(plain[i].predictability),
                               pct(ratio[i].f1),
                               pct(ratio[i].predictability),
                               locale.toString(ratio[i].pick_place_confusions)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      m_ablation->setItem(static_cast<int>(i), c, item);
    }
  }
  m_ablation->resizeColumnsToContents();
}

void AnalysisPanel::fillHandover() {
  const eval::HandoverDetection& h = m_report->handover;
  const QLocale locale;
  QString text = tr("<p><b>Hand-over detection</b> (all features, users folds): %1 of %2 hand-over trials detected "
                    "(%3 %) — a correct Hand Over from the giving to the receiving hand before the transfer.</p>")
                     .arg(h.detected)
                     .arg(h.trials)
                     .arg(locale.toString(100.0 * h.rate, 'f', 1));
  if (!h.lead_s.empty())
    text += tr("<p>Lead before the transfer: median %1 s over the detected trials (range %2 – %3 s).</p>")
                .arg(locale.toString(h.median_lead_s, 'f', 2),
                     locale.toString(*std::min_element(h.lead_s.begin(), h.lead_s.end()), 'f', 2),
                     locale.toString(*std::max_element(h.lead_s.begin(), h.lead_s.end()), 'f', 2));
  m_handover->setText(text);
}

}  // namespace intentscope::widgets
