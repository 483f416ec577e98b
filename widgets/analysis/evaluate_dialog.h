#pragma once

#include <QDialog>

#include "widgets/analysis/evaluation_runner.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace intentscope::widgets {

/// Analysis → Evaluate Study…: the options of `intentscope-cli evaluate`
/// (engine defaults) — feature sets and validations of the ablation, the
/// window Δt, the threshold, the scoring rule the report leads with, the AOI
/// geometry and the window-size sweep. All features × users always runs: the
/// other tabs are its.
class EvaluateDialog : public QDialog {
  Q_OBJECT

 public:
  explicit EvaluateDialog(QWidget* parent = nullptr);

  /// The dialog's state as settings, and back (for QSettings, as a map).
  EvaluationSettings settings() const;
  QVariantMap toMap() const;
  void fromMap(const QVariantMap& map);

 private:
  QList<QCheckBox*> m_sets;
  QComboBox* m_validation;
  QDoubleSpinBox* m_window;
  QDoubleSpinBox* m_threshold;
  QComboBox* m_scoring;
  QComboBox* m_aoi;
  QCheckBox* m_sweep;
};

}  // namespace intentscope::widgets
