#pragma once

#include <optional>

#include <QObject>
#include <QPointer>
#include <QString>
#include <QVariantMap>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;
class QProgressDialog;

namespace intentscope::widgets {

class AnalysisPanel;
class CompareRunner;
class EvaluationRunner;
struct CompareChoice;
struct CompareSide;
class ModelController;
class ReplaySession;
struct EvaluationSettings;

/// The Analysis menu and dock (issue 20): Evaluate Study… runs the CLI's
/// evaluation on the open study and its labels as edited off the GUI thread
/// (progress: stage and share; Cancel), the results fill the Analysis dock,
/// which is marked stale when the labels or the model change; a sample
/// double-clicked in it replays its trial and time with the scores of the
/// fold model that tested it. File → Export Report… writes the shown results.
class AnalysisController : public QObject {
  Q_OBJECT

 public:
  struct Options {
    bool dialogs = true;  ///< option and progress dialogs; off: status bar only
    /// The dialog's last options (AppSettings::evaluateOptions); may be null.
    QVariantMap* lastOptions = nullptr;
  };

  AnalysisController(ReplaySession* session, ModelController* models, QMainWindow* window, Options options);

  /// Adds Evaluate Study…, Compare…, Cancel and the dock's toggle.
  void populateMenu(QMenu* menu);
  /// Adds File → Export Report…, enabled while there are results to export.
  void populateFileMenu(QMenu* menu);
  QDockWidget* dock() const { return m_dock; }
  AnalysisPanel* panel() const { return m_panel; }
  EvaluationRunner* runner() const { return m_runner; }

  /// Asks for the options (a dialog), then evaluate().
  void chooseAndEvaluate();
  void evaluate(const EvaluationSettings& settings);
  void cancel();
  /// Analysis → Compare…: asks for the two sides (CompareDialog), then compare().
  void chooseAndCompare();
  /// Runs the comparison off the GUI thread (progress, Cancel); the results
  /// fill the Analysis dock's Compare tab.
  void compare(CompareSide a, CompareSide b);
  /// The side a dialog choice names (loading a model file or label version);
  /// nothing, with the error reported, when that fails.
  std::optional<CompareSide> resolve(const CompareChoice& choice, const QString& letter);
  CompareRunner* compareRunner() const { return m_compareRunner; }

  /// Writes the shown results as `intentscope-cli evaluate --out DIR` does
  /// (figures::WriteReportFiles); returns the error, or nothing.
  std::optional<QString> exportReport(const QString& dir);

 signals:
  void statusMessage(const QString& message, int timeoutMs);
  void errorOccurred(const QString& title, const QString& message);
  /// Replay `trialId` at `seconds` showing `hand` (MainWindow selects and seeks).
  void replayRequested(const QString& trialId, double seconds, int hand);

 private:
  void jump(const QString& trialId, double seconds, int hand);
  void compareJump(const QString& trialId, double seconds, int hand);
  void showProgress(const QString& title);
  void progress(int permille, const QString& stage);
  void ended();

  ReplaySession* m_session;
  ModelController* m_models;
  QMainWindow* m_window;
  Options m_options;
  AnalysisPanel* m_panel;
  QDockWidget* m_dock;
  EvaluationRunner* m_runner;
  CompareRunner* m_compareRunner;
  QPointer<QProgressDialog> m_progress;
  QAction* m_evaluateAction = nullptr;
  QAction* m_cancelAction = nullptr;
  QAction* m_exportAction = nullptr;
  QAction* m_compareAction = nullptr;
  QString m_lastStage;
  QString m_progressTitle;
};

}  // namespace intentscope::widgets
