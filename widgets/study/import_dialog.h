#pragma once

#include <filesystem>
#include <functional>

#include <QDialog>
#include <QString>

#include "engine/importers/hot3d.h"
#include "widgets/study/study_loader.h"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace intentscope::widgets {

/// File → Import Recording… (issue 21; docs/IMPORT.md, docs/GUI.md): the
/// format (HOT3D / Project Aria, or a lab's CSV logs through a mapping file),
/// the source (a HOT3D recording folder, or the mapping JSON), the study
/// folder to write (never the source) and, for HOT3D, the options a usable
/// study needs: the Aria device, the gaze file, the clock offset (derived or
/// given), the world frame, boxes of objects without a mesh, the pickable
/// objects and the place regions. Their text forms ("NAME=SX,SY,SZ", …) are
/// parsed by the engine (engine/importers/option_text.h), as the CLI's flags
/// are, into the same Hot3dOptions; Import refuses invalid input with the
/// engine's message and keeps the dialog open. The last choices (all but the
/// study folder and Replace) persist in QSettings group kSettingsGroup. The
/// import itself is the engine's, the same as `intentscope-cli import`.
class ImportDialog : public QDialog {
  Q_OBJECT

 public:
  enum class Format { kHot3d, kMapped };
  /// The QSettings group of the last choices.
  static inline const QString kSettingsGroup = QStringLiteral("importDialog");

  explicit ImportDialog(QWidget* parent = nullptr);

  Format format() const;
  QString source() const;
  QString output() const;
  bool overwrite() const;
  void setSource(const QString& source);
  void setOutput(const QString& output);

  /// The HOT3D options the fields say, parsed and checked by the engine
  /// (option_text.h, CheckHot3dOptions). Throws std::invalid_argument or
  /// intentscope::InputError with the engine's message, which names the
  /// field and, in a multi-line field, the line ("Object boxes, line 2: 'x'
  /// is not a number (in '0.1,x,0.2')").
  importers::Hot3dOptions hot3dOptions() const;
  /// The message Import showed for the last refused input; "" after a valid one.
  QString errorText() const;

  /// What the import runs (off the GUI thread, as StudyLoader's Prepare
  /// step): writes the study, reporting the importer's stages, and returns
  /// its folder; throws with the importer's message (file, line, field) on
  /// error, and std::runtime_error("import cancelled") when `cancel` is set.
  StudyLoader::Prepare importer() const;

  /// Import: refuses an empty source or study folder and HOT3D options that
  /// do not parse (the message under the fields, the field focused); else
  /// saves the choices and closes.
  void accept() override;

 private:
  void chooseSource();
  void chooseOutput();
  void suggestOutput();
  void updateEnabled();
  importers::Hot3dOptions readHot3dOptions(QWidget** culprit) const;
  void restoreChoices();
  void saveChoices() const;

  QComboBox* m_format;
  QLineEdit* m_source;
  QLineEdit* m_output;
  QString m_suggestedOutput;  ///< what suggestOutput last filled in: replaced when the source changes
  QGroupBox* m_hot3d;
  QComboBox* m_device;
  QComboBox* m_gaze;
  QCheckBox* m_clockDerived;
  QLineEdit* m_clockOffset;
  QComboBox* m_world;
  QPlainTextEdit* m_objectBoxes;
  QLineEdit* m_defaultBox;
  QLineEdit* m_pickable;
  QPlainTextEdit* m_placeRegions;
  QCheckBox* m_overwrite;
  QLabel* m_error;
};

}  // namespace intentscope::widgets
