#include "widgets/analysis/compare_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTabWidget>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "widgets/analysis/compare_runner.h"
#include "widgets/analysis/figure_view.h"

namespace intentscope::widgets {
namespace {

enum ChangedColumn { kWhere, kSpan, kFrames, kTruth, kA, kB, kChangedColumns };
enum Role { kTrialRole = Qt::UserRole + 1, kTimeRole, kHandRole };

QString percent(std::optional<double> v) { return v ? QLocale().toString(100 * *v, 'f', 1) : QStringLiteral("–"); }

QString delta(std::optional<double> v) {
  if (!v) return QStringLiteral("–");
  const QString text = QLocale().toString(100 * *v, 'f', 1);
  return *v > 0 ? QStringLiteral("+") + text : text;
}

}  // namespace

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
  m_summary =
      new QLabel(tr("Analysis → Compare… evaluates two models, label versions or settings on this study."), this);
  m_summary->setObjectName("compareSummary");
  m_summary->setWordWrap(true);
  m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName("compareTabs");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(m_summary);
  layout->addWidget(m_tabs, 1);

  auto* perClass = new QWidget(m_tabs);
  auto* perClassLayout = new QHBoxLayout(perClass);
  m_classes = new QTableWidget(perClass);
  m_classes->setObjectName("compareClasses");
  m_classes->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_classes->verticalHeader()->hide();
  auto* bars = new QWidget(perClass);
  auto* barsLayout = new QVBoxLayout(bars);
  barsLayout->setContentsMargins(0, 0, 0, 0);
  m_f1 = new FigureView(bars);
  m_f1->setObjectName("compare_f1");
  m_predictability = new FigureView(bars);
  m_predictability->setObjectName("compare_predictability");
  barsLayout->addWidget(m_f1);
  barsLayout->addWidget(m_predictability);
  perClassLayout->addWidget(m_classes, 2);
  perClassLayout->addWidget(bars, 3);
  m_tabs->addTab(perClass, tr("Per class"));

  auto* matrices = new QWidget(m_tabs);
  auto* matricesLayout = new QHBoxLayout(matrices);
  m_confusionA = new FigureView(matrices);
  m_confusionA->setObjectName("compare_confusion_a");
  m_confusionB = new FigureView(matrices);
  m_confusionB->setObjectName("compare_confusion_b");
  matricesLayout->addWidget(m_confusionA);
  matricesLayout->addWidget(m_confusionB);
  m_tabs->addTab(matrices, tr("Confusion matrices"));

  m_changed = new QTreeWidget(m_tabs);
  m_changed->setObjectName("compareChanged");
  m_changed->setColumnCount(kChangedColumns);
  m_changed->setHeaderLabels(
      {tr("Trial / hand"), tr("Time span [s]"), tr("Frames"), tr("True"), tr("A predicted"), tr("B predicted")});
  m_changed->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_tabs->addTab(m_changed, tr("Changed samples"));
  connect(m_changed, &QTreeWidget::itemActivated, this, &ComparePanel::activated);
  setResult(nullptr);
}

void ComparePanel::setResult(std::shared_ptr<const CompareResult> result) {
  m_result = std::move(result);
  m_stale = false;
  m_tabs->setEnabled(m_result != nullptr);
  m_changed->clear();
  m_classes->clearContents();
  m_classes->setRowCount(0);
  if (!m_result) return;
  const eval::Comparison& c = m_result->comparison;
  const QLocale locale;
  m_summary->setText(
      tr("<b>A</b>: %1 — macro F1 %2 %, predictability %3 %<br><b>B</b>: %4 — macro F1 %5 %, predictability %6 %<br>"
         "%7 samples in both; %8 changed their prediction: %9 now right (fixed), %10 now wrong (broken).")
          .arg(QString::fromStdString(c.a.name).toHtmlEscaped(), percent(c.a.f1), percent(c.a.predictability),
               QString::fromStdString(c.b.name).toHtmlEscaped(), percent(c.b.f1), percent(c.b.predictability),
               locale.toString(c.common_samples), locale.toString(static_cast<qlonglong>(c.changed.size())),
               locale.toString(c.fixed))
          .arg(locale.toString(c.broken)));
  for (const eval::NamedChart& chart : eval::ComparisonCharts(c)) {
    const QString name = QString::fromStdString(chart.name);
    for (FigureView* view : {m_f1, m_predictability, m_confusionA, m_confusionB})
      if (view->objectName() == name) view->setChart(chart);
  }
  fillClasses();
  fillChanged();
}

void ComparePanel::setStale(const QString& why) {
  if (!m_result || m_stale) return;
  m_stale = true;
  m_summary->setText(
      tr("<b>Stale:</b> %1 — compare again for current results.<br>%2").arg(why.toHtmlEscaped(), m_summary->text()));
}

void ComparePanel::fillClasses() {
  const eval::Comparison& c = m_result->comparison;
  const QStringList headers = {tr("Class"),       tr("F1 A [%]"),    tr("F1 B [%]"), tr("ΔF1"),
                               tr("Pred. A [%]"), tr("Pred. B [%]"), tr("ΔPred.")};
  m_classes->setColumnCount(static_cast<int>(headers.size()));
  m_classes->setHorizontalHeaderLabels(headers);
  int row = 0;
  for (const eval::ClassComparison& k : c.classes) {
    if (!k.predictability_a && !k.predictability_b) continue;  // never a true class
    m_classes->setRowCount(row + 1);
    const QStringList cells = {QString::fromStdString(k.label),
                               percent(k.f1_a),
                               percent(k.f1_b),
                               delta(k.f1_delta()),
                               percent(k.predictability_a),
                               percent(k.predictability_b),
                               delta(k.predictability_delta())};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (col == 0 && !k.color.empty()) item->setData(Qt::DecorationRole, QColor(QString::fromStdString(k.color)));
      m_classes->setItem(row, col, item);
    }
    ++row;
  }
  m_classes->resizeColumnsToContents();
}

void ComparePanel::fillChanged() {
  const eval::Comparison& c = m_result->comparison;
  const QLocale locale;
  const auto name = [&](int cls) {
    return cls < 0 ? tr("none") : QString::fromStdString(c.classes[static_cast<std::size_t>(cls)].label);
  };
  QTreeWidgetItem* trialItem = nullptr;
  int trialOf = -1;
  for (std::size_t i = 0; i < c.changed.size();) {
    const eval::ChangedSample& s = c.changed[i];
    // Consecutive frames with the same change make one span.
    std::size_t j = i;
    while (j + 1 < c.changed.size() && c.changed[j + 1].trial == s.trial && c.changed[j + 1].hand == s.hand &&
           c.changed[j + 1].frame == c.changed[j].frame + 1 && c.changed[j + 1].truth == s.truth &&
           c.changed[j + 1].predicted_a == s.predicted_a && c.changed[j + 1].predicted_b == s.predicted_b)
      ++j;
    const QString trial = QString::fromStdString(c.trial_ids[static_cast<std::size_t>(s.trial)]);
    if (s.trial != trialOf) {
      trialOf = s.trial;
      trialItem = new QTreeWidgetItem(m_changed, {trial});
      trialItem->setData(kWhere, kTrialRole, trial);
      trialItem->setData(kWhere, kTimeRole, s.time);
      trialItem->setData(kWhere, kHandRole, Index(s.hand));
    }
    auto* span = new QTreeWidgetItem(
        trialItem,
        {s.hand == Hand::kLeft ? tr("left") : tr("right"),
         QStringLiteral("%1 – %2").arg(locale.toString(s.time, 'f', 3), locale.toString(c.changed[j].time, 'f', 3)),
         locale.toString(static_cast<int>(j - i + 1)), name(s.truth), name(s.predicted_a), name(s.predicted_b)});
    span->setData(kWhere, kTrialRole, trial);
    span->setData(kWhere, kTimeRole, s.time);
    span->setData(kWhere, kHandRole, Index(s.hand));
    span->setTextAlignment(kFrames, Qt::AlignRight);
    // Green where B got it right, red where B lost it.
    if (s.fixed()) span->setForeground(kB, QColor(0, 120, 60));
    if (s.broken()) span->setForeground(kB, QColor(190, 30, 30));
    i = j + 1;
  }
  m_changed->expandToDepth(0);
}

void ComparePanel::activated(QTreeWidgetItem* item) {
  if (item == nullptr || item->data(kWhere, kTrialRole).toString().isEmpty()) return;
  emit jumpRequested(item->data(kWhere, kTrialRole).toString(), item->data(kWhere, kTimeRole).toDouble(),
                     item->data(kWhere, kHandRole).toInt() == 0 ? Hand::kLeft : Hand::kRight);
}

}  // namespace intentscope::widgets
