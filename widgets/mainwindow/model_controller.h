#pragma once

#include <functional>
#include <memory>

#include <QObject>
#include <QPointer>
#include <QString>

#include "engine/intent/intention_model.h"
#include "engine/study/label_versions.h"

class QAction;
class QMenu;
class QProgressDialog;
class QWidget;

namespace intentscope::widgets {

class ModelTrainer;
class ReplaySession;

/// Where the replay's intention model comes from (docs/GUI.md, "Intention
/// model") and the Model menu: a model file the researcher loads, a model
/// trained on the open study, or — for the demo study when none was chosen —
/// the demo study's model, cached in the model directory and trained once in
/// the background when missing. It sets ReplaySession's model; a failed load
/// keeps the previous one.
class ModelController : public QObject {
  Q_OBJECT

 public:
  struct Options {
    QString directory;            ///< where trained models go; empty = defaultModelDirectory()
    bool trainDemoModel = true;   ///< train the demo study's model when it is not cached
    bool progressDialogs = true;  ///< off for --screenshot runs
    /// Which labels a training learns from (LabelController::provenance); stored in the model.
    std::function<study::LabelsProvenance()> labelsProvenance;
  };

  ModelController(ReplaySession* session, QWidget* window, Options options);

  /// Adds Load Model…, Train on This Study, Cancel Training, Model Info… and
  /// Unload Model.
  void populateMenu(QMenu* menu);

  /// Loads a model file and makes it the session's model; on error reports
  /// (file and field named) and keeps the previous model.
  bool loadModel(const QString& file);
  /// Trains on the open study off the GUI thread (progress dialog, cancel)
  /// and adopts the result, saved in the model directory.
  void trainOnStudy();
  void cancelTraining();
  void unloadModel();
  /// Writes the session's model (atomically) to `file`; reports and returns false on error.
  bool saveModelAs(const QString& file);
  /// Scores with a model of an evaluation's fold (Analysis: a sample replayed
  /// with the scores that decided it); `what` names it ("fold users-2 …").
  /// Not remembered as the researcher's choice.
  void useEvaluationModel(std::shared_ptr<const intent::IntentionModel> model, const QString& what);
  /// What Model → Model Info… says: the model's file, where it came from
  /// (loaded, trained here, the demo study's cache), what it was trained on
  /// and how it scores; or how to get one.
  QString modelInfo() const;
  /// Shows modelInfo() in a dialog (object name "modelInfoDialog") that does
  /// not block the replay.
  void showModelInfo();
  /// The open study changed; for the demo study without a chosen model, the
  /// demo model is used (or trained).
  void studyOpened(bool isDemo);

  /// A model and where it came from (its file, or what it is).
  struct NamedModel {
    std::shared_ptr<const intent::IntentionModel> model;
    QString source;
  };
  /// The researcher's model (loaded, trained or the demo's; not an
  /// evaluation's fold model shown for a sample), and the one before it —
  /// what Analysis → Compare… offers.
  NamedModel currentModel() const { return m_current; }
  NamedModel previousModel() const { return m_previous; }

  /// The model file the researcher chose (loaded or trained), remembered in
  /// the settings; empty for none or the automatic demo model.
  QString chosenFile() const { return m_chosenFile; }
  QString directory() const { return m_options.directory; }
  ModelTrainer* trainer() const { return m_trainer; }

 signals:
  void errorOccurred(const QString& title, const QString& message);
  /// For the status bar; `timeoutMs` 0 = until replaced (where a model went).
  void statusMessage(const QString& message, int timeoutMs);
  /// The researcher's model changed (a load, a training, an unload).
  void currentModelChanged();

 private:
  enum class Training { kNone, kStudy, kDemo };
  /// Where the session's model came from (modelInfo()).
  enum class Origin { kNone, kLoaded, kTrained, kDemo, kEvaluation };

  /// Makes `model` the session's and the researcher's current model.
  void adopt(std::shared_ptr<const intent::IntentionModel> model, const QString& source);
  void startTraining(Training kind, const QString& file, const QString& what);
  void showProgress(int done, int total, const QString& stage);
  void trainingEnded();
  void updateActions();

  ReplaySession* m_session;
  QWidget* m_window;
  Options m_options;
  ModelTrainer* m_trainer;
  QString m_chosenFile;
  NamedModel m_current, m_previous;
  Origin m_origin = Origin::kNone;
  Training m_training = Training::kNone;
  QString m_trainingWhat;
  QPointer<QProgressDialog> m_progress;
  QAction* m_trainAction = nullptr;
  QAction* m_cancelAction = nullptr;
  QAction* m_unloadAction = nullptr;
  QAction* m_saveAsAction = nullptr;
};

}  // namespace intentscope::widgets
