#pragma once

#include <filesystem>
#include <functional>

#include <QDialog>

#include "widgets/study/study_loader.h"

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace intentscope::widgets {

/// File → Import Recording… (issue 21; docs/IMPORT.md): the format (HOT3D /
/// Project Aria, or a lab's CSV logs through a mapping file), the source (a
/// HOT3D recording folder, or the mapping JSON), the study folder to write
/// (never the source) and, for HOT3D, the Aria device. The import itself is
/// the engine's (engine/importers), the same as `intentscope-cli import`.
class ImportDialog : public QDialog {
  Q_OBJECT

 public:
  enum class Format { kHot3d, kMapped };

  explicit ImportDialog(QWidget* parent = nullptr);

  Format format() const;
  QString source() const;
  QString output() const;
  bool overwrite() const;
  void setSource(const QString& source);
  void setOutput(const QString& output);

  /// What the import runs (off the GUI thread, as StudyLoader's Prepare
  /// step): writes the study, reporting the importer's stages, and returns
  /// its folder; throws with the importer's message (file, line, field) on
  /// error, and std::runtime_error("import cancelled") when `cancel` is set.
  StudyLoader::Prepare importer() const;

 private:
  void chooseSource();
  void chooseOutput();
  void suggestOutput();

  QComboBox* m_format;
  QLineEdit* m_source;
  QLineEdit* m_output;
  QComboBox* m_device;
  QCheckBox* m_overwrite;
};

}  // namespace intentscope::widgets
