#pragma once

#include <memory>

#include <QHash>
#include <QWidget>

#include "engine/common/hand.h"
#include "engine/eval/evaluation.h"
#include "widgets/export/figure_export.h"

class QLabel;
class QTabWidget;
class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace intentscope::widgets {

class ComparePanel;
class FigureView;

/// The Analysis dock (issue 20): an evaluation's results, in tabs — the
/// confusion matrix (hover: counts and shares; click a cell: the samples
/// behind it by trial; double-click a sample: the replay jumps there), per
/// class, window size, earliness, the ablation of both scoring rules and
/// hand-over detection. The figures are the report's own (eval::ReportFigures),
/// so the window shows exactly what `intentscope-cli evaluate` writes.
class AnalysisPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AnalysisPanel(QWidget* parent = nullptr);

  void setReport(std::shared_ptr<const eval::Report> report);
  std::shared_ptr<const eval::Report> report() const { return m_report; }
  /// Marks the results as no longer those of the labels or model now open.
  void setStale(const QString& why);
  bool isStale() const { return m_stale; }

  QTabWidget* tabs() const { return m_tabs; }
  /// The Compare tab (Analysis → Compare…), usable without an evaluation.
  ComparePanel* comparePanel() const { return m_compare; }
  /// The figure view of report figure `name` (eval::ReportFigures), if shown.
  FigureView* figure(const QString& name) const { return m_figures.value(name); }
  QTreeWidget* sampleList() const { return m_samples; }
  /// Every figure shown, in tab order, for File → Export Figure…; `current`
  /// receives the index of the current tab's first figure.
  QList<FigureSource> figureSources(int* current = nullptr) const;
  /// Lists the samples of confusion cell (truth, predicted) — class indices.
  void showCell(int truth, int predicted);
  /// The tooltip of a confusion cell.
  QString cellText(int truth, int predicted) const;

 signals:
  /// A sample was double-clicked: replay `trialId` at `seconds`, showing `hand`.
  void jumpRequested(const QString& trialId, double seconds, intentscope::Hand hand);

 private:
  FigureView* addFigure(QWidget* page, const QString& name);
  void fillAblation();
  void fillHandover();
  void sampleActivated(QTreeWidgetItem* item);

  std::shared_ptr<const eval::Report> m_report;
  std::vector<int> m_rows;  ///< confusion figure row → class
  bool m_stale = false;
  QLabel* m_banner;
  QTabWidget* m_tabs;
  QHash<QString, FigureView*> m_figures;
  QTreeWidget* m_samples;
  QLabel* m_cellTitle;
  QTableWidget* m_ablation;
  QLabel* m_handover;
  ComparePanel* m_compare;
};

}  // namespace intentscope::widgets
