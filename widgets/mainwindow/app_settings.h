#pragma once

#include <QByteArray>
#include <QMap>
#include <QVariantMap>
#include <QString>
#include <QStringList>

namespace intentscope::widgets {

/// The desktop tool's persistent settings (QSettings, under the organization
/// and application names set once in main()). The keys are defined once, in
/// app_settings.cpp; load() (and loadLanguage(), the part main() needs before
/// the window) is the only place that reads them and save() the only place
/// that writes them.
struct AppSettings {
  static constexpr int kMaxRecentStudies = 10;

  QByteArray windowGeometry;
  QByteArray windowState;     ///< dock layout (QMainWindow::saveState)
  QString lastStudy;          ///< directory of the study open at exit
  QString lastTrial;          ///< trial id selected at exit
  QStringList recentStudies;  ///< most recent first, at most kMaxRecentStudies
  double playbackSpeed = 1.0;
  QString gripperMesh;  ///< user-chosen gripper mesh file; empty = built-in
  QString modelFile;    ///< the intention model the researcher chose; empty = none (demo: automatic)
  QString timelineHand = QStringLiteral("acting");  ///< HandSelection: acting, left, right
  /// Per study directory, the label version last edited there ("" or absent = labels.csv).
  QMap<QString, QString> labelVersions;
  /// Analysis → Evaluate Study…'s last options (EvaluateDialog::toMap).
  QVariantMap evaluateOptions;
  /// View → Language: "" = the system's, else a languageChoices() entry
  /// (translations.h); takes effect at the next start.
  QString language;

  static AppSettings load();
  void save() const;
  /// Moves `dir` to the front of recentStudies (deduplicated, capped).
  void addRecentStudy(const QString& dir);
  /// Reads only the language, for main() before any window exists.
  static QString loadLanguage();
};

}  // namespace intentscope::widgets
