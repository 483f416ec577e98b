#include "widgets/mainwindow/translations.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QMenuBar>
#include <QTranslator>
#include <gtest/gtest.h>

#include "widgets/mainwindow/main_window.h"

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
  EXPECT_EQ(translator.translate("intentscope::widgets::StudyTreeModel", "%n trial(s)", nullptr, 3),
            QStringLiteral("%n Durchgänge"));
}

TEST(TranslationTest, TheGermanCatalogueHasNoUnfinishedEntry) {
  QFile ts(QStringLiteral(INTENTSCOPE_SOURCE_DIR "/translations/intentscope_de.ts"));
  ASSERT_TRUE(ts.open(QIODevice::ReadOnly)) << ts.fileName().toStdString();
  const QString text = QString::fromUtf8(ts.readAll());
  EXPECT_GT(text.count(QStringLiteral("<message")), 100);
  EXPECT_EQ(text.count(QStringLiteral("type=\"unfinished\"")), 0)
      << "translate the new strings in translations/intentscope_de.ts (Qt Linguist, or by hand)";
}

}  // namespace
}  // namespace intentscope::widgets
