// Japanese beside German (issue 23): the window in Japanese has a glyph for
// every character it shows (a CJK font, Debian fonts-noto-cjk), Qt's own
// dialogs follow the language (qt6-translations-l10n), and View → Language
// is remembered and applied at the next start.

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>

#include <QAbstractButton>
#include <QApplication>
#include <QFile>
#include <QFontDatabase>
#include <QLibraryInfo>
#include <QXmlStreamReader>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDockWidget>
#include <QFontInfo>
#include <QFontMetrics>
#include <QGlyphRun>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QRawFont>
#include <QRegularExpression>
#include <QSet>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTextDocumentFragment>
#include <QTextLayout>
#include <gtest/gtest.h>

#include "tests/support/gui_test.h"
#include "tests/support/run_command.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/test_study.h"
#include "widgets/labeling/label_document.h"
#include "widgets/mainwindow/app_settings.h"
#include "widgets/mainwindow/language_menu.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translations.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

/// A text as a widget shows it, with the font it is drawn in.
struct Shown {
  QString text;
  QFont font;
  QString where;  ///< object name or class, for the failure message
};

QString withoutMnemonics(QString text) {
  text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
  text.remove(QLatin1Char('&'));
  return text.replace(QLatin1Char('\x01'), QLatin1Char('&'));
}

QString plain(const QString& text) {
  return Qt::mightBeRichText(text) ? QTextDocumentFragment::fromHtml(text).toPlainText() : text;
}

void collectMenu(const QMenu* menu, const QFont& font, QList<Shown>& out) {
  out.append({withoutMnemonics(menu->title()), font, menu->objectName()});
  for (const QAction* action : menu->actions()) {
    if (action->menu() != nullptr) {
      collectMenu(action->menu(), action->menu()->font(), out);
    } else if (!action->isSeparator()) {
      out.append({withoutMnemonics(action->text()), font, menu->objectName()});
      out.append({action->toolTip(), font, menu->objectName()});
    }
  }
}

/// Every text the window shows now, or shows when a menu opens or the mouse
/// hovers: titles, menus, labels, buttons, tabs, headers, the cells of the
/// views' first rows, tooltips and the status bar.
QList<Shown> shownTexts(MainWindow& window) {
  QList<Shown> out;
  out.append({window.windowTitle(), window.font(), QStringLiteral("window title")});
  out.append({window.statusBar()->currentMessage(), window.statusBar()->font(), QStringLiteral("status bar")});
  for (const QAction* menu : window.menuBar()->actions())
    if (menu->menu() != nullptr) collectMenu(menu->menu(), window.menuBar()->font(), out);
  for (QWidget* widget : window.findChildren<QWidget*>()) {
    const QString where =
        widget->objectName().isEmpty() ? QString::fromLatin1(widget->metaObject()->className()) : widget->objectName();
    const QFont font = widget->font();
    out.append({plain(widget->toolTip()), font, where});
    if (auto* label = qobject_cast<QLabel*>(widget)) out.append({plain(label->text()), font, where});
    if (auto* button = qobject_cast<QAbstractButton*>(widget))
      out.append({withoutMnemonics(button->text()), font, where});
    if (auto* box = qobject_cast<QGroupBox*>(widget)) out.append({withoutMnemonics(box->title()), font, where});
    if (auto* dock = qobject_cast<QDockWidget*>(widget)) out.append({dock->windowTitle(), font, where});
    if (auto* tabs = qobject_cast<QTabBar*>(widget))
      for (int i = 0; i < tabs->count(); ++i) out.append({tabs->tabText(i), font, where});
    if (auto* combo = qobject_cast<QComboBox*>(widget))
      for (int i = 0; i < combo->count(); ++i) out.append({combo->itemText(i), font, where});
    if (auto* header = qobject_cast<QHeaderView*>(widget); header != nullptr && header->model() != nullptr)
      for (int i = 0; i < header->count(); ++i)
        out.append({header->model()->headerData(i, header->orientation()).toString(), font, where});
    if (auto* view = qobject_cast<QAbstractItemView*>(widget); view != nullptr && view->model() != nullptr) {
      const QAbstractItemModel* model = view->model();
      const std::function<void(const QModelIndex&, int)> walk = [&](const QModelIndex& parent, int depth) {
        for (int row = 0; row < std::min(model->rowCount(parent), 3); ++row)
          for (int column = 0; column < model->columnCount(parent); ++column) {
            const QModelIndex index = model->index(row, column, parent);
            out.append({index.data().toString(), font, where});
            out.append({plain(index.data(Qt::ToolTipRole).toString()), font, where});
            if (column == 0 && depth < 3) walk(index, depth + 1);
          }
      };
      walk({}, 0);
    }
  }
  return out;
}

bool hasCjk(const QString& text) {
  return std::any_of(text.begin(), text.end(), [](QChar c) {
    return c.script() == QChar::Script_Han || c.script() == QChar::Script_Hiragana ||
           c.script() == QChar::Script_Katakana;
  });
}

/// One character as a painter draws it in `font` (font merging and all), 32 px.
QImage render(QFont font, const QString& character) {
  font.setPixelSize(32);
  QImage image(72, 72, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setFont(font);
  painter.setPen(Qt::black);
  painter.drawText(image.rect(), Qt::AlignCenter, character);
  return image;
}

/// The characters of `shown` that would be drawn as a missing-glyph box:
/// laid out as the widget lays them out, a glyph is the font's .notdef
/// (index 0), or the character's rendering equals that of a code point no
/// font has (U+10FFFD), which is the box.
QString missingGlyphs(const Shown& shown) {
  QString missing;
  QTextLayout layout(shown.text, shown.font);
  layout.beginLayout();
  while (layout.createLine().isValid()) {
  }
  layout.endLayout();
  bool notdef = false;
  for (const QGlyphRun& run : layout.glyphRuns())
    for (quint32 glyph : run.glyphIndexes()) notdef = notdef || glyph == 0;
  constexpr char32_t kNoFontHasIt = 0x10FFFD;
  const QImage box = render(shown.font, QString::fromUcs4(&kNoFontHasIt, 1));
  std::set<char32_t> seen;
  for (const char32_t c : shown.text.toUcs4()) {
    if (c < 0x80 || QChar::isSpace(c) || !seen.insert(c).second) continue;
    const QString character = QString::fromUcs4(&c, 1);
    if (render(shown.font, character) == box) missing += character;
  }
  if (notdef && missing.isEmpty()) missing = QStringLiteral("(a .notdef glyph)");
  return missing;
}

class JapaneseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new fs::path(testing::SaveTestStudy("japanese")); }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* JapaneseTest::dir_ = nullptr;

// The Japanese window, studied and on its first trial: every CJK text it
// shows is drawn with real glyphs. The same check on a Latin-only font
// without fallback (what a system without fonts-noto-cjk draws) finds the
// boxes, so the check can tell.
TEST_F(JapaneseTest, EveryCharacterTheJapaneseWindowShowsHasAGlyph) {
  const testing::ScopedLocale japanese(QLocale(QLocale::Japanese, QLocale::Japan));
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  MainWindow window(options);
  window.resize(1400, 860);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(dir_->string()))) << window.lastError().toStdString();
  ASSERT_TRUE(testing::WaitForAnalysis(*window.session()));
  QApplication::processEvents();
  ASSERT_FALSE(window.grab().isNull());
  EXPECT_EQ(window.menuBar()->actions().value(0)->text(), QStringLiteral("ファイル(&F)"));

  QList<Shown> japaneseTexts;
  QSet<QString> seen;  // an action's tooltip repeats its text
  for (const Shown& shown : shownTexts(window))
    if (hasCjk(shown.text) && !seen.contains(shown.text + shown.font.key())) {
      seen.insert(shown.text + shown.font.key());
      japaneseTexts.append(shown);
    }
  ASSERT_GT(japaneseTexts.size(), 60) << "the window shows little Japanese: is the catalogue loaded?";
  QStringList problems;
  for (const Shown& shown : japaneseTexts)
    if (const QString missing = missingGlyphs(shown); !missing.isEmpty())
      problems
          << QStringLiteral("%1 in \"%2\" (%3, font %4)").arg(missing, shown.text, shown.where, shown.font.family());
  EXPECT_TRUE(problems.isEmpty()) << "missing glyphs (install fonts-noto-cjk):\n  "
                                  << problems.join(QStringLiteral("\n  ")).toStdString();

  int boxed = 0;
  for (Shown shown : japaneseTexts) {
    shown.font = QFont(QStringLiteral("DejaVu Sans"));
    shown.font.setStyleStrategy(QFont::NoFontMerging);
    boxed += missingGlyphs(shown).isEmpty() ? 0 : 1;
  }
  EXPECT_EQ(boxed, japaneseTexts.size()) << "the check does not see the boxes of a font without Japanese";
}

/// `text` drawn in `font` with `ink` on `paper`, cropped to its ink.
QImage renderText(const QFont& font, const QString& text, const QColor& ink, const QColor& paper) {
  const QFontMetrics metrics(font);
  QImage image(metrics.horizontalAdvance(text) + 16, metrics.height() + 16, QImage::Format_RGB32);
  image.fill(paper);
  {
    QPainter painter(&image);
    painter.setFont(font);
    painter.setPen(ink);
    painter.drawText(QPoint(8, 8 + metrics.ascent()), text);
  }
  QRect inked;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (image.pixel(x, y) != paper.rgb()) inked |= QRect(x, y, 1, 1);
  return image.copy(inked);
}

/// The smallest mean absolute grey difference of `templ` placed anywhere in
/// `region` of `image`.
double bestMatch(const QImage& image, const QRect& region, const QImage& templ) {
  const QImage a = image.convertToFormat(QImage::Format_Grayscale8);
  const QImage t = templ.convertToFormat(QImage::Format_Grayscale8);
  double best = 255.0;
  for (int y = region.top(); y + t.height() <= region.bottom() + 1; ++y)
    for (int x = region.left(); x + t.width() <= region.right() + 1; ++x) {
      long sum = 0;
      for (int ty = 0; ty < t.height(); ++ty) {
        const uchar* row = a.constScanLine(y + ty) + x;
        const uchar* trow = t.constScanLine(ty);
        for (int tx = 0; tx < t.width(); ++tx) sum += std::abs(int(row[tx]) - int(trow[tx]));
      }
      best = std::min(best, static_cast<double>(sum) / (t.width() * t.height()));
    }
  return best;
}

// What a researcher whose system speaks Japanese sees: the program started
// with LANG=ja_JP.UTF-8 (nothing else says Japanese), and its screenshot's
// menu bar compared with renderings of the same titles — once in the
// window's font (CJK glyphs through fontconfig's fallback) and once as the
// boxes Qt draws for characters no font has (what a system without
// fonts-noto-cjk shows).
// Every title must look like the first far more than like the second (the
// katakana titles match the first to the pixel; a few kanji differ by
// their hinting, a mean grey difference of ≈ 19 against ≈ 47 for boxes).
// Without a CJK font the test fails (checked with a fontconfig that has
// only DejaVu).
TEST_F(JapaneseTest, AScreenshotUnderLangJapaneseShowsGlyphsNotBoxes) {
  INTENTSCOPE_REQUIRE_GL();
  const fs::path png = fs::temp_directory_path() / ("intentscope-ja-" + std::to_string(::getpid()) + ".png");
  fs::remove(png);
  const testing::CommandResult result = testing::RunCommand(
      "env LANG=ja_JP.UTF-8 LC_ALL= LC_MESSAGES= LANGUAGE= XDG_CONFIG_HOME=" +
      (fs::temp_directory_path() / "intentscope-ja-config").string() + " " + INTENTSCOPE_GUI_EXECUTABLE + " --open " +
      dir_->string() + " --size 1400x860 --screenshot " + png.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const QImage shot(QString::fromStdString(png.string()));
  fs::remove(png);
  ASSERT_FALSE(shot.isNull());

  // The titles as the Japanese window has them, and its menu bar's font and colours.
  const testing::ScopedLocale japanese(QLocale(QLocale::Japanese, QLocale::Japan));
  MainWindow::Options options;
  options.restoreSession = false;
  options.reopenLastStudy = false;
  MainWindow window(options);
  const QMenuBar* bar = window.menuBar();
  const QColor ink = bar->palette().color(QPalette::ButtonText);
  const QRect strip(0, 0, shot.width(), 40);
  const QColor paper = shot.pixelColor(shot.width() - 4, 4);  // the bar's right end holds no title
  int titles = 0;
  for (const QAction* menu : bar->actions()) {
    QString title = withoutMnemonics(menu->text());
    title.remove(QRegularExpression(QStringLiteral("\\(.\\)$")));  // "ファイル(F)": the accelerator apart
    if (!hasCjk(title)) continue;
    ++titles;
    // The reference must itself be glyphs (no CJK font: no reference); the
    // boxes are what this Qt draws for characters no font has.
    ASSERT_TRUE(missingGlyphs({title, bar->font(), {}}).isEmpty()) << title.toStdString() << ": no CJK font";
    constexpr char32_t kNoFontHasIt = 0x10FFFD;
    const QString box = QString::fromUcs4(&kNoFontHasIt, 1).repeated(static_cast<int>(title.toUcs4().size()));
    const double glyphs = bestMatch(shot, strip, renderText(bar->font(), title, ink, paper));
    const double boxed = bestMatch(shot, strip, renderText(bar->font(), box, ink, paper));
    EXPECT_LT(glyphs, 0.5 * boxed) << title.toStdString() << ": looks like boxes (glyphs " << glyphs << ", boxes "
                                   << boxed << ")";
  }
  EXPECT_GE(titles, 5) << "the program under LANG=ja_JP.UTF-8 shows few Japanese menus";
}

// Every string of the Japanese catalogue, not only those on screen now
// (dialogs, errors, the 3D view's labels), in the fonts the window uses.
TEST_F(JapaneseTest, EveryJapaneseTranslationHasGlyphsInTheWindowsFonts) {
  QFile ts(QStringLiteral(INTENTSCOPE_SOURCE_DIR "/translations/intentscope_ja.ts"));
  ASSERT_TRUE(ts.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&ts);
  QStringList translations;
  while (!xml.atEnd())
    if (xml.readNext() == QXmlStreamReader::StartElement &&
        (xml.name() == QLatin1String("translation") || xml.name() == QLatin1String("numerusform"))) {
      const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
      if (hasCjk(text)) translations << plain(withoutMnemonics(text));
    }
  ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  ASSERT_GT(translations.size(), 350);
  std::set<QString> families;
  QStringList problems;
  for (const QFont& font : {QApplication::font(), QApplication::font("QMenu"), QApplication::font("QHeaderView"),
                            QFontDatabase::systemFont(QFontDatabase::FixedFont)}) {
    if (!families.insert(font.family()).second) continue;
    for (const QString& text : translations)
      if (const QString missing = missingGlyphs({text, font, {}}); !missing.isEmpty())
        problems << QStringLiteral("%1 in \"%2\" (font %3)").arg(missing, text, font.family());
  }
  EXPECT_TRUE(problems.isEmpty()) << problems.join(QStringLiteral("\n  ")).toStdString();
}

// A refused label edit names the broken rule in the window's language: the
// widgets word it from the engine's values (its own text is English, for
// the CLI), numbers and segments included.
TEST(LanguageTest, ARefusedLabelEditIsExplainedInTheWindowsLanguage) {
  study::LoadedStudy loaded = testing::MakeTestStudy();
  LabelDocument document;
  document.reset(std::make_shared<const study::Study>(std::move(loaded.study)), loaded.labels);
  const QString trial = QString::fromUtf8(testing::kFirstTestTrial);
  std::vector<study::Segment> segments = document.trialSegments(trial);
  ASSERT_FALSE(segments.empty());
  study::Segment overlapping = segments.front();
  overlapping.start = (segments.front().start + segments.front().end) / 2;
  overlapping.end = segments.front().end + 0.1;
  segments.push_back(overlapping);
  const auto why = [&](const QLocale& locale) {
    const testing::ScopedLocale scoped(locale);
    return document.edit(trial, segments, QStringLiteral("probe")).value_or(QString());
  };
  const QString english = why(QLocale(QLocale::English, QLocale::UnitedStates));
  EXPECT_TRUE(english.contains(QStringLiteral("no overlap — overlaps the pick of "))) << english.toStdString();
  const QString german = why(QLocale(QLocale::German, QLocale::Germany));
  EXPECT_TRUE(german.contains(QStringLiteral("keine Überlappung — überlappt das Greifen von ")))
      << german.toStdString();
  const QString japanese = why(QLocale(QLocale::Japanese, QLocale::Japan));
  EXPECT_TRUE(japanese.contains(QStringLiteral("重なりなし — "))) << japanese.toStdString();
  EXPECT_TRUE(japanese.contains(QStringLiteral("の把持 ["))) << japanese.toStdString();
  EXPECT_FALSE(japanese.contains(QStringLiteral("overlap"))) << japanese.toStdString();
}

// Qt's own dialogs follow: the standard buttons come from Qt's catalogue
// (qtbase_XX.qm, Debian qt6-translations-l10n), loaded beside ours.
TEST(LanguageTest, QtsOwnDialogButtonsFollowTheLanguage) {
  for (const auto& [locale, cancel] :
       {std::pair{QLocale(QLocale::Japanese, QLocale::Japan), QStringLiteral("キャンセル")},
        std::pair{QLocale(QLocale::German, QLocale::Germany), QStringLiteral("Abbrechen")}}) {
    const testing::ScopedLocale scoped(locale);
    QMessageBox box(QMessageBox::Question, QStringLiteral("?"), QStringLiteral("?"),
                    QMessageBox::Ok | QMessageBox::Cancel);
    EXPECT_EQ(box.button(QMessageBox::Cancel)->text(), cancel)
        << locale.name().toStdString() << ": is qt6-translations-l10n installed ("
        << QLibraryInfo::path(QLibraryInfo::TranslationsPath).toStdString() << ")?";
  }
}

QMenu* languageMenu(MainWindow& window) {
  auto* menu = window.findChild<QMenu*>(QStringLiteral("languageMenu"));
  if (menu != nullptr) emit menu->aboutToShow();  // what opening it does: check the current choice
  return menu;
}

QString checkedLanguage(MainWindow& window) {
  for (QAction* action : languageMenu(window)->actions())
    if (action->isChecked()) return action->objectName();
  return {};
}

// Each language is named in itself, so it can be found in a window one
// cannot read; only "System" is translated.
TEST(LanguageTest, TheLanguageMenuNamesEachLanguageInItself) {
  for (const auto& [locale, system] :
       {std::pair{QLocale(QLocale::English, QLocale::UnitedStates), QStringLiteral("&System")},
        std::pair{QLocale(QLocale::German, QLocale::Germany), QStringLiteral("&System")},
        std::pair{QLocale(QLocale::Japanese, QLocale::Japan), QStringLiteral("システム(&S)")}}) {
    const testing::ScopedLocale scoped(locale);
    MainWindow::Options options;
    options.restoreSession = false;
    MainWindow window(options);
    QMenu* menu = languageMenu(window);
    ASSERT_NE(menu, nullptr);
    QStringList texts;
    for (QAction* action : menu->actions()) texts << action->text();
    EXPECT_EQ(texts, QStringList({system, "English", "Deutsch", "日本語"})) << locale.name().toStdString();
    EXPECT_EQ(checkedLanguage(window), QStringLiteral("language-system"));
  }
}

// A choice is kept in the settings, says that it applies at the next start
// (in the window's language and the chosen one), and the next start — a new
// process reading those settings — speaks it, whatever LANG says.
TEST(LanguageTest, AChosenLanguageIsKeptAndSpokenAtTheNextStart) {
  QSettings().clear();
  {
    MainWindow::Options options;
    options.reopenLastStudy = false;
    options.errorDialogs = false;
    options.trainDemoModel = false;
    MainWindow window(options);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QAction* japanese = window.findChild<QAction*>(QStringLiteral("language-ja"));
    ASSERT_NE(japanese, nullptr);
    japanese->trigger();
    EXPECT_EQ(window.statusBar()->currentMessage(),
              QStringLiteral("The language changes the next time Intentscope starts.\n"
                             "言語は次回 Intentscope を起動したときに切り替わります。"));
    EXPECT_EQ(window.menuBar()->actions().value(0)->text(), QStringLiteral("&File")) << "no live switch";
    window.close();
  }
  EXPECT_EQ(AppSettings::loadLanguage(), QStringLiteral("ja"));
  {
    MainWindow::Options options;
    options.reopenLastStudy = false;
    options.errorDialogs = false;
    MainWindow window(options);
    EXPECT_EQ(checkedLanguage(window), QStringLiteral("language-ja"));
    window.findChild<QAction*>(QStringLiteral("language-system"))->trigger();
    window.close();
  }
  EXPECT_EQ(AppSettings::loadLanguage(), QString());
  QSettings().clear();

  // The program's own settings file, in a private XDG_CONFIG_HOME.
  const fs::path config = fs::temp_directory_path() / ("intentscope-language-" + std::to_string(::getpid()));
  fs::remove_all(config);
  const auto help = [&](const QString& language) {
    QSettings settings(QString::fromStdString((config / "Intentscope" / "intentscope.conf").string()),
                       QSettings::IniFormat);
    settings.setValue("ui/language", language);
    settings.sync();
    // stdout only: what --help prints
    return testing::RunCommand("(env LANG=C LC_ALL= LANGUAGE= XDG_CONFIG_HOME=" + config.string() + " " +
                               INTENTSCOPE_GUI_EXECUTABLE + " --help 2>/dev/null)");
  };
  testing::CommandResult result = help(QStringLiteral("ja"));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("把持・配置の意図のスタディを再生し、分析します。"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("使い方:"), std::string::npos) << "Qt's own catalogue: " << result.output;
  result = help(QStringLiteral("de"));
  EXPECT_NE(result.output.find("Greif- und Ablege-Intentionsstudien abspielen und analysieren."), std::string::npos)
      << result.output;
  result = help(QString());
  EXPECT_NE(result.output.find("Replay and analyse pick/place intention studies."), std::string::npos) << result.output;
  fs::remove_all(config);
}

// The system's language: LANG=ja_JP.UTF-8 alone makes the program Japanese.
TEST(LanguageTest, LangJapaneseMakesTheProgramJapanese) {
  const testing::CommandResult result =
      testing::RunCommand("(env LANG=ja_JP.UTF-8 LC_ALL= LC_MESSAGES= LANGUAGE= XDG_CONFIG_HOME=" +
                          (fs::temp_directory_path() / "intentscope-no-config").string() + " " +
                          INTENTSCOPE_GUI_EXECUTABLE + " --help 2>/dev/null)");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("開くスタディのフォルダー"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace intentscope::widgets
