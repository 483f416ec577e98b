#include "widgets/mainwindow/model_controller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QProgressDialog>

#include "widgets/intent/model_files.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {

ModelController::ModelController(ReplaySession* session, QWidget* window, Options options)
    : QObject(window), m_session(session), m_window(window), m_options(std::move(options)),
      m_trainer(new ModelTrainer(this)) {
  if (m_options.directory.isEmpty()) m_options.directory = defaultModelDirectory();
  connect(m_trainer, &ModelTrainer::progress, this, &ModelController::showProgress);
  connect(m_trainer, &ModelTrainer::finished, this,
          [this](const QString& file, std::shared_ptr<const intent::IntentionModel> model) {
            const Training kind = m_training;
            trainingEnded();
            // A demo model trained in the background never replaces a model chosen meanwhile.
            if (kind == Training::kDemo && m_session->model()) return;
            if (kind == Training::kStudy) m_chosenFile = file;
            m_session->setModel(std::move(model), file);
            updateActions();
            emit statusMessage(tr("Intention model trained and saved as %1").arg(file));
          });
  connect(m_trainer, &ModelTrainer::failed, this, [this](const QString& message) {
    trainingEnded();
    if (!m_session->model()) m_session->setModelStatus(tr("training failed — see the error message"));
    emit errorOccurred(tr("Training failed"), message);
  });
  connect(m_session, &ReplaySession::studyChanged, this, &ModelController::updateActions);
}

void ModelController::populateMenu(QMenu* menu) {
  QAction* load = menu->addAction(tr("&Load Model…"), this, [this] {
    const QString start = m_chosenFile.isEmpty() ? m_options.directory : QFileInfo(m_chosenFile).path();
    const QString file = QFileDialog::getOpenFileName(m_window, tr("Load intention model"), start,
                                                      tr("Intention models (*.json);;All files (*)"));
    if (!file.isEmpty()) loadModel(file);
  });
  load->setObjectName("loadModelAction");
  m_trainAction = menu->addAction(tr("&Train on This Study"), this, &ModelController::trainOnStudy);
  m_trainAction->setObjectName("trainModelAction");
  m_cancelAction = menu->addAction(tr("&Cancel Training"), this, &ModelController::cancelTraining);
  m_cancelAction->setObjectName("cancelTrainingAction");
  menu->addSeparator();
  m_unloadAction = menu->addAction(tr("&Unload Model"), this, &ModelController::unloadModel);
  m_unloadAction->setObjectName("unloadModelAction");
  updateActions();
}

bool ModelController::loadModel(const QString& file) {
  try {
    std::shared_ptr<const intent::IntentionModel> model = loadModelFile(file);
    m_chosenFile = QFileInfo(file).absoluteFilePath();
    m_session->setModel(std::move(model), m_chosenFile);
    updateActions();
    emit statusMessage(tr("Intention model: %1").arg(m_chosenFile));
    return true;
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot load intention model"), describeModelError(e, file));
    return false;
  }
}

void ModelController::trainOnStudy() {
  const auto study = m_session->study();
  if (!study) {
    emit errorOccurred(tr("Cannot train a model"), tr("Open a study first (File → Open Study…)."));
    return;
  }
  const QString name = QString::fromStdString(study->name);
  startTraining(Training::kStudy, trainedModelFile(m_options.directory, m_session->directory(), name), name);
}

void ModelController::studyOpened(bool isDemo) {
  updateActions();
  if (m_session->model()) return;
  if (!isDemo) {
    if (m_training == Training::kNone) m_session->setModelStatus({});
    return;
  }
  const QString file = demoModelFile(m_options.directory);
  if (QFileInfo::exists(file)) {
    try {
      m_session->setModel(loadModelFile(file), file);
      updateActions();
      return;
    } catch (const std::exception&) {
      // A broken cache is not the researcher's file: train it again below.
    }
  }
  if (!m_options.trainDemoModel) {
    m_session->setModelStatus(tr("no model of the demo study yet (run intentscope once to train it)"));
    return;
  }
  if (m_training == Training::kNone) startTraining(Training::kDemo, file, tr("the demo study"));
}

void ModelController::startTraining(Training kind, const QString& file, const QString& what) {
  m_training = kind;
  m_trainingWhat = what;
  m_trainer->train(m_session->study(), m_session->labels(), file, what);
  // The demo model trains quietly (first launch must not wait on a dialog);
  // an explicit training shows a dialog that does not block the replay.
  if (kind == Training::kStudy && m_options.progressDialogs) {
    if (!m_progress) {
      m_progress = new QProgressDialog(m_window);
      m_progress->setObjectName("trainProgress");
      m_progress->setWindowTitle(tr("Training"));
      m_progress->setWindowModality(Qt::NonModal);
      m_progress->setAutoClose(false);
      m_progress->setAutoReset(false);
      m_progress->setAttribute(Qt::WA_DeleteOnClose);
      connect(m_progress, &QProgressDialog::canceled, this, &ModelController::cancelTraining);
    }
    m_progress->setRange(0, 0);
    m_progress->setLabelText(tr("Training on %1…").arg(what));
    m_progress->show();
  }
  if (!m_session->model()) m_session->setModelStatus(tr("training a model of %1…").arg(what));
  updateActions();
}

void ModelController::showProgress(int done, int total, const QString& stage) {
  if (m_progress) {
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    m_progress->setLabelText(tr("Training on %1: %2").arg(m_trainingWhat, stage));
  }
  if (!m_session->model()) m_session->setModelStatus(tr("training a model of %1 — %2").arg(m_trainingWhat, stage));
  emit statusMessage(tr("Training on %1: %2").arg(m_trainingWhat, stage));
}

void ModelController::cancelTraining() {
  if (m_training == Training::kNone) return;
  m_trainer->cancel();
  trainingEnded();
  if (!m_session->model())
    m_session->setModelStatus(tr("training cancelled — Model → Train on This Study starts it again"));
  emit statusMessage(tr("Training cancelled"));
}

void ModelController::unloadModel() {
  m_chosenFile.clear();
  m_session->setModel(nullptr, {});
  m_session->setModelStatus({});
  updateActions();
}

void ModelController::trainingEnded() {
  m_training = Training::kNone;
  if (m_progress) {
    m_progress->disconnect(this);  // closing a progress dialog emits canceled()
    m_progress->close();
  }
  updateActions();
}

void ModelController::updateActions() {
  if (m_trainAction != nullptr) m_trainAction->setEnabled(m_session->study() != nullptr);
  if (m_cancelAction != nullptr) m_cancelAction->setEnabled(m_training != Training::kNone);
  if (m_unloadAction != nullptr) m_unloadAction->setEnabled(m_session->model() != nullptr);
}

}  // namespace intentscope::widgets
