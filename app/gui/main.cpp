// intentscope: the desktop tool. Composition only; see widgets/.
//
//   intentscope [OPTION]... [DIR]
//   intentscope [--open DIR|demo] [--trial ID] [--time S] [--model FILE]
//               [--hand acting|left|right] [--gripper-mesh FILE] [--eye-view]
//               [--screenshot FILE.png [--size WxH]]
//
// `intentscope DIR` is `intentscope --open DIR` (what a file manager or the
// desktop entry's Exec passes; a file:// URL works too). `--open demo` opens
// the built-in simulated study (generated on first use), as the CLI's STUDY
// argument `demo` does.
//
// Exit status (docs/GUI.md "Running it"): 0 on success; 1 on any error — a bad
// command line (the message, then "Try 'intentscope --help'…"), and with
// --screenshot an unreadable study, unknown trial, missing mesh, bad model
// file or no OpenGL 3.3: the problem goes to stderr, no dialog waits for a
// click. The screenshot waits until the trial's features (and scores) are
// computed.

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string_view>

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QSize>
#include <QStringList>
#include <QThread>
#include <QUrl>

#include "engine/common/version.h"
#include "widgets/mainwindow/app_settings.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/translations.h"
#include "widgets/replay/replay_session.h"
#include "widgets/sceneview/scene_view.h"

namespace {

using intentscope::widgets::AppSettings;
using intentscope::widgets::MainWindow;

// The --open value that means the demo study, as the CLI's STUDY argument.
constexpr auto kDemoStudyArgument = "demo";
// The window size of --screenshot runs unless --size says otherwise.
constexpr QSize kScreenshotSize(1600, 1000);

/// "WxH" (e.g. 1400x860) as a size of at least 320×240; nullopt otherwise.
std::optional<QSize> parseSize(const QString& text) {
  const QStringList parts = text.split(QLatin1Char('x'));
  if (parts.size() != 2) return std::nullopt;
  bool okWidth = false, okHeight = false;
  const QSize size(parts[0].toInt(&okWidth), parts[1].toInt(&okHeight));
  if (!okWidth || !okHeight || size.width() < 320 || size.height() < 240) return std::nullopt;
  return size;
}

/// A command-line problem, the GNU way: the message, then where to read
/// more, both on stderr. Returns the exit status, 1.
int usageError(const QString& message) {
  std::fprintf(stderr, "intentscope: %s\n%s\n", qPrintable(message),
               qPrintable(QApplication::translate("main", "Try 'intentscope --help' for more information.")));
  return 1;
}

/// Qt's usage line, options and arguments, then what a GNU --help ends with:
/// the exit status.
QString helpText(const QCommandLineParser& parser) {
  // The usage line names the program, not the path it was started by (which
  // help2man would copy into the man page).
  QString usage = parser.helpText();
  const QString path = QApplication::arguments().value(0);
  if (const qsizetype at = usage.indexOf(path); at >= 0 && !path.isEmpty())
    usage.replace(at, path.size(), QStringLiteral("intentscope"));
  return usage + QLatin1Char('\n') +
         QApplication::translate("main",
                                 "Exit status:\n"
                                 "  0  success\n"
                                 "  1  a bad command line, or with --screenshot any problem (printed on stderr)\n");
}

/// Processes events until the 3D view has a context (or failed to) and the
/// trial's features are computed, at most `timeoutMs`, then lets pending
/// repaints run.
void settle(MainWindow& window, int timeoutMs) {
  QElapsedTimer timer;
  timer.start();
  const auto waiting = [&] {
    return (!window.sceneView()->glReady() && window.sceneView()->glError().isEmpty()) ||
           window.session()->isAnalysisPending();
  };
  while (timer.elapsed() < timeoutMs && waiting()) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    QThread::msleep(5);
  }
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
}

}  // namespace

// Whether the command line asks only for text (--help, --version): that
// needs no display, so help2man, a terminal over ssh or a headless build
// machine get it from a QCoreApplication (a QApplication would abort there,
// finding no X server).
bool onlyText(int argc, char* argv[]) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "-h" || a == "--help" || a == "-v" || a == "--version") return true;
  }
  return false;
}

int main(int argc, char* argv[]) {
  const std::unique_ptr<QCoreApplication> application = onlyText(argc, argv)
                                                            ? std::make_unique<QCoreApplication>(argc, argv)
                                                            : std::make_unique<QApplication>(argc, argv);
  QCoreApplication& app = *application;
  QApplication::setOrganizationName("Intentscope");
  QApplication::setApplicationName("intentscope");
  QApplication::setApplicationVersion(QString::fromUtf8(intentscope::EngineVersion().data()));
  // View → Language, read before any tr() (help, menus); a --screenshot run
  // reads no settings (docs/GUI.md), so it follows LANG like the system does.
  const QStringList arguments = QApplication::arguments();
  const bool batchRun = std::any_of(arguments.begin() + 1, arguments.end(), [](const QString& a) {
    return a == QLatin1String("--screenshot") || a.startsWith(QLatin1String("--screenshot="));
  });
  const QString language = batchRun ? QString() : AppSettings::loadLanguage();
  if (!language.isEmpty()) QLocale::setDefault(intentscope::widgets::localeForLanguage(language));
  intentscope::widgets::installTranslations(app, intentscope::widgets::localeForLanguage(language));

  QCommandLineParser parser;
  parser.setApplicationDescription(QApplication::translate("main", "Replay and analyse pick/place intention studies."));
  const QCommandLineOption help(QStringList{"h", "help"},
                                QApplication::translate("main", "Display this help and exit."));
  parser.addOption(help);
  const QCommandLineOption version(QStringList{"v", "version"},
                                   QApplication::translate("main", "Print the version and exit."));
  parser.addOption(version);
  const QCommandLineOption open(
      QStringList{"o", "open"},
      QApplication::translate("main", "Open the study in <dir>, or 'demo' for the built-in simulated study."), "dir");
  const QCommandLineOption trial(QStringList{"t", "trial"}, QApplication::translate("main", "Select trial <id>."),
                                 "id");
  const QCommandLineOption time("time", QApplication::translate("main", "Seek to <seconds> of the trial."), "seconds");
  const QCommandLineOption model(
      QStringList{"m", "model"},
      QApplication::translate("main", "Score with the intention model <file> (from intentscope-cli train)."), "file");
  const QCommandLineOption hand(
      "hand", QApplication::translate("main", "Show the <hand> in the timelines: acting, left or right."), "hand");
  const QCommandLineOption mesh("gripper-mesh", QApplication::translate("main", "Draw the grippers with mesh <file>."),
                                "file");
  const QCommandLineOption eye("eye-view", QApplication::translate("main", "Start in the participant's-eye view."));
  const QCommandLineOption screenshot("screenshot",
                                      QApplication::translate("main", "Render the window into <png> and exit."), "png");
  const QCommandLineOption size(
      "size",
      QApplication::translate("main", "Window size <WxH>, e.g. 1400x860 (with --screenshot 1600x1000 unless given)."),
      "WxH");
  parser.addOptions({open, trial, time, model, hand, mesh, eye, screenshot, size});
  parser.addPositionalArgument(
      "DIR", QApplication::translate("main", "The study folder to open, the same as --open DIR."), "[DIR]");
  if (!parser.parse(arguments)) return usageError(parser.errorText());
  // Without a QApplication (onlyText) there can be no window: a "--help"
  // that the parser took as an option's value still gets the help.
  if (parser.isSet(help) || (qobject_cast<QApplication*>(application.get()) == nullptr && !parser.isSet(version))) {
    std::fputs(qPrintable(helpText(parser)), stdout);
    return 0;
  }
  if (parser.isSet(version)) {
    std::printf("intentscope %s\n", qPrintable(QApplication::applicationVersion()));
    return 0;
  }

  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1)
    return usageError(
        QApplication::translate("main", "one study folder at most, got %1").arg(positional.join(QLatin1Char(' '))));
  if (!positional.isEmpty() && parser.isSet(open))
    return usageError(QApplication::translate("main", "give the study as DIR or with --open, not both"));
  QString study = parser.isSet(open) ? parser.value(open) : positional.value(0);
  if (study.startsWith(QLatin1String("file:"))) study = QUrl(study).toLocalFile();

  const bool batch = parser.isSet(screenshot);
  QSize windowSize = kScreenshotSize;
  if (parser.isSet(size)) {
    const std::optional<QSize> parsed = parseSize(parser.value(size));
    if (!parsed)
      return usageError(
          QApplication::translate("main", "--size expects WxH (at least 320x240), got \"%1\"").arg(parser.value(size)));
    windowSize = *parsed;
  }
  MainWindow::Options options;
  options.restoreSession = !batch;
  options.reopenLastStudy = study.isEmpty();
  options.errorDialogs = !batch;
  options.trainDemoModel = !batch;
  MainWindow window(options);
  if (batch || parser.isSet(size)) window.resize(windowSize);
  window.show();
  if (batch) settle(window, 5000);

  bool ok = true;
  if (parser.isSet(hand)) {
    const auto selection = intentscope::widgets::parseHandSelection(parser.value(hand));
    if (!selection) {
      usageError(
          QApplication::translate("main", "--hand expects acting, left or right, got \"%1\"").arg(parser.value(hand)));
      ok = false;
    } else {
      window.setHandSelection(*selection);
    }
  }
  if (parser.isSet(mesh)) ok = window.loadGripperMesh(parser.value(mesh)) && ok;
  if (ok && parser.isSet(model)) ok = window.loadModel(parser.value(model));
  if (!study.isEmpty())
    ok = ok && (study == QLatin1String(kDemoStudyArgument) ? window.openDemoStudyNow() : window.openStudyNow(study));
  if (ok && parser.isSet(trial)) ok = window.selectTrial(parser.value(trial));
  if (ok && parser.isSet(time)) {
    bool number = false;
    const double seconds = parser.value(time).toDouble(&number);
    if (!number) {
      usageError(QApplication::translate("main", "--time expects seconds, got \"%1\"").arg(parser.value(time)));
      ok = false;
    } else {
      window.seek(seconds);
    }
  }
  if (parser.isSet(eye)) {
    if (auto* action = window.findChild<QAction*>("eyeViewAction")) action->setChecked(true);
  }
  if (!batch) return QApplication::exec();

  settle(window, 60000);
  if (!window.sceneView()->glReady()) ok = false;  // the error was printed when it happened
  if (ok) ok = window.saveScreenshot(parser.value(screenshot));
  return ok ? 0 : 1;
}
