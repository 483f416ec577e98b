#include "widgets/mainwindow/app_settings.h"

#include <QSettings>

namespace intentscope::widgets {
namespace {
constexpr auto kWindowGeometry = "window/geometry";
constexpr auto kWindowState = "window/state";
constexpr auto kLastStudy = "study/last";
constexpr auto kLastTrial = "study/lastTrial";
constexpr auto kRecentStudies = "study/recent";
constexpr auto kPlaybackSpeed = "playback/speed";
constexpr auto kGripperMesh = "scene/gripperMesh";
constexpr auto kModelFile = "model/file";
constexpr auto kTimelineHand = "timelines/hand";
constexpr auto kLabelVersions = "labels/versions";  // a map: study directory → version
constexpr auto kEvaluateOptions = "analysis/evaluateOptions";
constexpr auto kLanguage = "ui/language";
}  // namespace

AppSettings AppSettings::load() {
  const QSettings settings;
  AppSettings s;
  s.windowGeometry = settings.value(kWindowGeometry).toByteArray();
  s.windowState = settings.value(kWindowState).toByteArray();
  s.lastStudy = settings.value(kLastStudy).toString();
  s.lastTrial = settings.value(kLastTrial).toString();
  s.recentStudies = settings.value(kRecentStudies).toStringList().mid(0, kMaxRecentStudies);
  s.playbackSpeed = settings.value(kPlaybackSpeed, 1.0).toDouble();
  s.gripperMesh = settings.value(kGripperMesh).toString();
  s.modelFile = settings.value(kModelFile).toString();
  s.timelineHand = settings.value(kTimelineHand, s.timelineHand).toString();
  const QVariantMap versions = settings.value(kLabelVersions).toMap();
  for (auto it = versions.begin(); it != versions.end(); ++it) s.labelVersions.insert(it.key(), it.value().toString());
  s.evaluateOptions = settings.value(kEvaluateOptions).toMap();
  s.language = loadLanguage();
  return s;
}

QString AppSettings::loadLanguage() { return QSettings().value(kLanguage).toString(); }

void AppSettings::save() const {
  QSettings settings;
  settings.setValue(kWindowGeometry, windowGeometry);
  settings.setValue(kWindowState, windowState);
  settings.setValue(kLastStudy, lastStudy);
  settings.setValue(kLastTrial, lastTrial);
  settings.setValue(kRecentStudies, recentStudies);
  settings.setValue(kPlaybackSpeed, playbackSpeed);
  settings.setValue(kGripperMesh, gripperMesh);
  settings.setValue(kModelFile, modelFile);
  settings.setValue(kTimelineHand, timelineHand);
  QVariantMap versions;
  for (auto it = labelVersions.begin(); it != labelVersions.end(); ++it)
    if (!it.value().isEmpty()) versions.insert(it.key(), it.value());
  settings.setValue(kLabelVersions, versions);
  settings.setValue(kEvaluateOptions, evaluateOptions);
  settings.setValue(kLanguage, language);
}

void AppSettings::addRecentStudy(const QString& dir) {
  recentStudies.removeAll(dir);
  recentStudies.prepend(dir);
  while (recentStudies.size() > kMaxRecentStudies) recentStudies.removeLast();
}

}  // namespace intentscope::widgets
