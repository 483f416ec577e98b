#include "widgets/intent/model_files.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "engine/sim/demo_study.h"

namespace intentscope::widgets {

QString defaultModelDirectory() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/models");
}

QString demoModelFile(const QString& directory) {
  return QDir(directory).filePath(
      QStringLiteral("demo-study-sim%1-model%2.json").arg(sim::kSimulatorVersion).arg(intent::kModelSchemaVersion));
}

QString trainedModelFile(const QString& directory, const QString& studyDir, const QString& studyName) {
  QString name;
  for (const QChar c : studyName) name += c.isLetterOrNumber() || c == '-' || c == '_' ? c : QChar('_');
  if (name.isEmpty()) name = QStringLiteral("study");
  const QByteArray hash =
      QCryptographicHash::hash(QFileInfo(studyDir).absoluteFilePath().toUtf8(), QCryptographicHash::Sha1);
  return QDir(directory).filePath(QStringLiteral("%1-%2.json").arg(name, QString::fromLatin1(hash.toHex().left(8))));
}

std::shared_ptr<const intent::IntentionModel> loadModelFile(const QString& file) {
  return std::make_shared<const intent::IntentionModel>(intent::LoadIntentionModel(file.toStdString()));
}

QString describeModelError(const std::exception& error, const QString& file) {
  return QCoreApplication::translate("ModelFiles", "Cannot load the intention model %1:\n%2")
      .arg(file, QString::fromUtf8(error.what()));
}

}  // namespace intentscope::widgets
