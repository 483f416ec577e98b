#include "widgets/mainwindow/translations.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QTranslator>
#include <QTreeView>
#include <gtest/gtest.h>

#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/playback/playback_bar.h"
#include "widgets/replay/replay_session.h"
#include "widgets/study/study_browser.h"

namespace intentscope::widgets {
namespace {

// Settings are isolated for the whole executable (main_window_test.cpp).

QStringList MenuTitles(const QLocale& locale) {
  const QList<QTranslator*> installed = installTranslations(*qApp, locale);
  MainWindow::Options options;
  options.restoreSession = false;
  QStringList titles;
  {
    MainWindow window(options);
    for (QAction* menu : window.menuBar()->actions()) titles << menu->text();
  }
  for (QTranslator* t : installed) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
  return titles;
}

TEST(TranslationTest, GermanLocaleTranslatesTheMenusAndEnglishKeepsTheSource) {
  const QStringList german = MenuTitles(QLocale(QLocale::German, QLocale::Germany));
  ASSERT_GE(german.size(), 5);
  EXPECT_EQ(german[0], QStringLiteral("&Datei"));
  EXPECT_TRUE(german.contains(QStringLiteral("&Wiedergabe"))) << german.join(", ").toStdString();
  const QStringList english = MenuTitles(QLocale(QLocale::English, QLocale::UnitedStates));
  EXPECT_EQ(english[0], QStringLiteral("&File"));
  EXPECT_EQ(english.size(), german.size());
}

TEST(TranslationTest, TheCompiledCatalogueIsEmbeddedWithItsPluralForms) {
  QTranslator translator;
  ASSERT_TRUE(translator.load(QStringLiteral(":/i18n/intentscope_de.qm")));
  EXPECT_EQ(translator.translate("intentscope::widgets::MainWindow", "&Playback"), QStringLiteral("&Wiedergabe"));
  EXPECT_EQ(translator.translate("intentscope::widgets::StudyTreeModel", "%1 — %n trial(s)", nullptr, 3),
            QStringLiteral("%1 — %n Durchgänge"));
  EXPECT_EQ(translator.translate("intentscope::widgets::StudyTreeModel", "%1 — %n trial(s)", nullptr, 1),
            QStringLiteral("%1 — %n Durchgang"));
}

TEST(TranslationTest, TheJapaneseCatalogueIsEmbeddedWithItsPluralForm) {
  QTranslator translator;
  ASSERT_TRUE(translator.load(QStringLiteral(":/i18n/intentscope_ja.qm")));
  EXPECT_EQ(translator.translate("intentscope::widgets::MainWindow", "&Playback"), QStringLiteral("再生(&P)"));
  EXPECT_EQ(translator.translate("intentscope::widgets::StudyTreeModel", "%1 — %n trial(s)", nullptr, 1),
            QStringLiteral("%1 — 試行 %n 件"));
}

// English keeps its source texts but needs a catalogue for its plurals
// ("36 trials", not "36 trial(s)"); a language without a catalogue of its
// own (here French, or the C locale) falls back to it.
TEST(TranslationTest, EnglishPluralsComeFromTheEnglishCatalogue) {
  for (const QLocale& locale :
       {QLocale(QLocale::English, QLocale::UnitedKingdom), QLocale(QLocale::French, QLocale::France), QLocale::c()}) {
    const QList<QTranslator*> installed = installTranslations(*qApp, locale);
    EXPECT_EQ(QCoreApplication::translate("intentscope::widgets::StudyTreeModel", "%1 — %n trial(s)", nullptr, 36),
              QStringLiteral("%1 — 36 trials"))
        << locale.name().toStdString();
    EXPECT_EQ(QCoreApplication::translate("intentscope::widgets::StudyTreeModel", "%1 — %n block(s)", nullptr, 1),
              QStringLiteral("%1 — 1 block"))
        << locale.name().toStdString();
    EXPECT_EQ(QCoreApplication::translate("intentscope::widgets::MainWindow", "&Playback"),
              QStringLiteral("&Playback"));
    for (QTranslator* t : installed) {
      QCoreApplication::removeTranslator(t);
      delete t;
    }
  }
}

// The status bar says what is being computed, and stops saying it once it
// is done, in any language: the window tracks that state, not the text.
TEST(TranslationTest, TheGermanStatusBarClearsOnceTheFeaturesAreComputed) {
  const testing::ScopedLocale german(QLocale(QLocale::German, QLocale::Germany));
  const std::filesystem::path dir = testing::SaveTestStudy("status-de");
  {
    MainWindow::Options options;
    options.restoreSession = false;
    MainWindow window(options);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir.string()))) << window.lastError().toStdString();
    const QString computing =
        QCoreApplication::translate("intentscope::widgets::MainWindow", "computing features of %1…")
            .arg(QString::fromUtf8(testing::kFirstTestTrial));
    ASSERT_TRUE(computing.startsWith(QStringLiteral("Merkmale"))) << computing.toStdString();
    if (window.session()->isAnalysisPending()) {
      EXPECT_EQ(window.statusBar()->currentMessage(), computing);
    }
    ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
    QApplication::processEvents();
    EXPECT_FALSE(window.statusBar()->currentMessage().contains(QStringLiteral("Merkmale")))
        << window.statusBar()->currentMessage().toStdString();
    // Another trial: the message comes and goes again.
    ASSERT_TRUE(window.selectTrial(QStringLiteral("P01-left-00")));
    ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
    QApplication::processEvents();
    EXPECT_FALSE(window.statusBar()->currentMessage().contains(QStringLiteral("Merkmale")))
        << window.statusBar()->currentMessage().toStdString();
  }
  std::filesystem::remove_all(dir);
}

// One window, one decimal separator: the time readout, the speed box and the
// trial durations all follow the locale.
TEST(TranslationTest, GermanNumbersUseTheDecimalCommaThroughoutTheWindow) {
  const testing::ScopedLocale german(QLocale(QLocale::German, QLocale::Germany));
  const std::filesystem::path dir = testing::SaveTestStudy("numbers-de");
  {
    MainWindow::Options options;
    options.restoreSession = false;
    MainWindow window(options);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir.string()))) << window.lastError().toStdString();
    window.seek(0.8);
    auto* readout = window.playbackBar()->findChild<QLabel*>(QStringLiteral("timeReadout"));
    ASSERT_NE(readout, nullptr);
    EXPECT_EQ(readout->text(), QStringLiteral("0,800 / 2,000 s"));
    EXPECT_EQ(window.playbackBar()->speedBox()->text(), QStringLiteral("1,0×"));
    const QAbstractItemModel* tree = window.studyBrowser()->tree()->model();
    const QModelIndex block = tree->index(0, 0, tree->index(0, 0));
    EXPECT_EQ(tree->index(0, tree->columnCount(block) - 1, block).data().toString(), QStringLiteral("2,00"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intentscope::widgets
