#pragma once

#include <array>
#include <memory>

#include <QDialog>
#include <QString>
#include <QStringList>

#include "engine/intent/training.h"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;

namespace intentscope::widgets {

/// What one side of Analysis → Compare… is to be.
struct CompareChoice {
  enum class Kind { kCurrentModel, kPreviousModel, kModelFile, kCrossValidation };
  Kind kind = Kind::kCurrentModel;
  QString modelFile;     ///< kModelFile
  QString labelVersion;  ///< kCrossValidation: "" = the labels as edited
  double windowS = intent::kDefaultWindowS;
  intent::Scoring scoring = intent::TrainingOptions{}.scoring;
};

/// Analysis → Compare…: sides A and B, each the current model, the previous
/// one (before the last load or training), a model file, or a cross-validation
/// of the labels as edited or of a saved label version with its own window
/// and scoring rule. Defaults: A the previous model, B the current one (after
/// a retrain: what the relabel changed), else the two label sets.
class CompareDialog : public QDialog {
  Q_OBJECT

 public:
  struct Offer {
    QString currentModel;       ///< its name; empty: no model
    QString previousModel;      ///< its name; empty: none
    QStringList labelVersions;  ///< saved versions (not "")
  };
  CompareDialog(const Offer& offer, QWidget* parent = nullptr);

  CompareChoice choice(int side) const;
  /// Selects the entry of `kind` (and version) on `side`; false if not offered.
  bool select(int side, CompareChoice::Kind kind, const QString& version = {});

  void accept() override;

 private:
  struct SideWidgets {
    QGroupBox* box = nullptr;
    QComboBox* what = nullptr;
    QDoubleSpinBox* window = nullptr;
    QComboBox* scoring = nullptr;
    QString file;
  };
  void whatChanged(int side);

  std::array<SideWidgets, 2> m_sides;
};

}  // namespace intentscope::widgets
