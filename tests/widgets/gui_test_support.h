#pragma once

// Helpers shared by the widget tests: a private QSettings location (tests
// never touch the user's settings) and image statistics.

#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <QCoreApplication>
#include <QImage>
#include <QList>
#include <QLocale>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>
#include <gtest/gtest.h>

#include "tests/widgets/simulated_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translations.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::testing {

/// Per-channel variance of the grey levels in `region` of `image`.
inline double GreyVariance(const QImage& image, const QRect& region) {
  double sum = 0.0, sum2 = 0.0;
  long n = 0;
  const QRect r = region.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const double g = qGray(image.pixel(x, y));
      sum += g;
      sum2 += g * g;
      ++n;
    }
  if (n == 0) return 0.0;
  const double mean = sum / static_cast<double>(n);
  return sum2 / static_cast<double>(n) - mean * mean;
}

/// Processes events until the session's current trial has its features (and
/// scores, with a model) or failed, at most `ms`; false on time-out.
inline bool WaitForAnalysis(const widgets::ReplaySession& session, int ms = 30000) {
  return QTest::qWaitFor([&] { return !session.isAnalysisPending(); }, ms);
}

/// Makes `locale` the default QLocale (number formats) and installs its
/// translations (installTranslations) for the guard's lifetime.
class ScopedLocale {
 public:
  explicit ScopedLocale(const QLocale& locale) {
    QLocale::setDefault(locale);
    m_translators = widgets::installTranslations(*QCoreApplication::instance(), locale);
  }
  ~ScopedLocale() {
    for (QTranslator* translator : m_translators) {
      QCoreApplication::removeTranslator(translator);
      delete translator;
    }
    QLocale::setDefault(m_previous);
  }
  ScopedLocale(const ScopedLocale&) = delete;
  ScopedLocale& operator=(const ScopedLocale&) = delete;

 private:
  QLocale m_previous;
  QList<QTranslator*> m_translators;
};

/// Installs a temporary settings directory for the whole test binary.
class IsolatedSettings : public ::testing::Environment {
 public:
  void SetUp() override {
    QStandardPaths::setTestModeEnabled(true);
    const QString dir = QString::fromStdString(
        (std::filesystem::temp_directory_path() / ("intentscope-settings-" + std::to_string(::getpid()))).string());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
    QSettings().clear();
  }
};

/// A shown main window on the tiny simulated study, its first trial
/// selected: no session restored, intention models cached in `models`.
inline std::unique_ptr<widgets::MainWindow> OpenTinyStudyWindow(const std::filesystem::path& models) {
  widgets::MainWindow::Options options;
  options.restoreSession = false;
  options.modelDirectory = QString::fromStdString(models.string());
  auto window = std::make_unique<widgets::MainWindow>(options);
  window->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  EXPECT_TRUE(window->openStudyNow(QString::fromStdString(TinySimulatedStudy().directory.string())));
  return window;
}

}  // namespace intentscope::testing
