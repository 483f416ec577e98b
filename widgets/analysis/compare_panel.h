#pragma once

#include <memory>

#include <QWidget>

#include "engine/common/hand.h"

class QLabel;
class QTableWidget;
class QTabWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace intentscope::widgets {

struct CompareResult;
class FigureView;

/// The Analysis dock's Compare tab (issue 20): two evaluations of the open
/// study side by side — per class F1 and predictability with their deltas
/// (a table and the two as bars), the two confusion matrices, and the
/// samples whose prediction changed, grouped by trial; double-click one to
/// replay it, as a confusion cell's samples.
class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ComparePanel(QWidget* parent = nullptr);

  void setResult(std::shared_ptr<const CompareResult> result);
  /// Marks the comparison as no longer of the labels or models now open.
  void setStale(const QString& why);
  bool isStale() const { return m_stale; }
  std::shared_ptr<const CompareResult> result() const { return m_result; }
  QTableWidget* classTable() const { return m_classes; }
  QTreeWidget* changedList() const { return m_changed; }
  QLabel* summary() const { return m_summary; }
  QTabWidget* tabs() const { return m_tabs; }

 signals:
  void jumpRequested(const QString& trialId, double seconds, intentscope::Hand hand);

 private:
  void fillClasses();
  void fillChanged();
  void activated(QTreeWidgetItem* item);

  std::shared_ptr<const CompareResult> m_result;
  bool m_stale = false;
  QLabel* m_summary;
  QTabWidget* m_tabs;
  QTableWidget* m_classes;
  FigureView* m_f1;
  FigureView* m_predictability;
  FigureView* m_confusionA;
  FigureView* m_confusionB;
  QTreeWidget* m_changed;
};

}  // namespace intentscope::widgets
