#include "widgets/mainwindow/model_controller.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStringList>

#include "widgets/intent/model_files.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {
// How long a passing status message (progress, "cancelled") stays.
constexpr int kTransientStatusMs = 8000;

QString fromView(std::string_view text) { return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size())); }
}  // namespace

ModelController::ModelController(ReplaySession* session, QWidget* window, Options options)
    : QObject(window),
      m_session(session),
      m_window(window),
      m_options(std::move(options)),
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
            m_origin = kind == Training::kStudy ? Origin::kTrained : Origin::kDemo;
            adopt(std::move(model), file);
            updateActions();
            emit statusMessage(tr("Intention model trained and saved as %1").arg(file), 0);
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
  QAction* info = menu->addAction(tr("Model &Info…"), this, &ModelController::showModelInfo);
  info->setObjectName("modelInfoAction");
  m_saveAsAction = menu->addAction(tr("&Save Model As…"), this, [this] {
    const QString file = QFileDialog::getSaveFileName(m_window, tr("Save intention model"), m_options.directory,
                                                      tr("Intention model (*.json)"));
    if (!file.isEmpty()) saveModelAs(file);
  });
  m_saveAsAction->setObjectName("saveModelAsAction");
  m_unloadAction = menu->addAction(tr("&Unload Model"), this, &ModelController::unloadModel);
  m_unloadAction->setObjectName("unloadModelAction");
  updateActions();
}

bool ModelController::loadModel(const QString& file) {
  try {
    std::shared_ptr<const intent::IntentionModel> model = loadModelFile(file);
    m_chosenFile = QFileInfo(file).absoluteFilePath();
    m_origin = Origin::kLoaded;
    adopt(std::move(model), m_chosenFile);
    updateActions();
    emit statusMessage(tr("Intention model: %1").arg(m_chosenFile), 0);
    return true;
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot load intention model"), describeModelError(e, file));
    return false;
  }
}

void ModelController::adopt(std::shared_ptr<const intent::IntentionModel> model, const QString& source) {
  if (m_current.model && m_current.model != model) m_previous = m_current;
  m_current = {model, source};
  m_session->setModel(std::move(model), source);
  emit currentModelChanged();
}

void ModelController::useEvaluationModel(std::shared_ptr<const intent::IntentionModel> model, const QString& what) {
  m_chosenFile.clear();
  m_origin = Origin::kEvaluation;
  m_session->setModel(std::move(model), what);
  updateActions();
  emit statusMessage(tr("Scores of %1").arg(what), 0);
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
      adopt(loadModelFile(file), file);
      m_origin = Origin::kDemo;
      updateActions();
      return;
    } catch (const std::exception&) {
      // A broken cache is not the researcher's file: train it again below.
    }
  }
  if (!m_options.trainDemoModel) {
    m_session->setModelStatus(tr("No model of the demo study yet: Model → Train on This Study trains one."));
    return;
  }
  if (m_training == Training::kNone) startTraining(Training::kDemo, file, tr("the demo study"));
}

void ModelController::startTraining(Training kind, const QString& file, const QString& what) {
  m_training = kind;
  m_trainingWhat = what;
  m_trainer->train(m_session->study(), m_session->labels(), file, what,
                   m_options.labelsProvenance ? m_options.labelsProvenance() : study::LabelsProvenance{});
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
  emit statusMessage(tr("Training on %1: %2").arg(m_trainingWhat, stage), kTransientStatusMs);
}

void ModelController::cancelTraining() {
  if (m_training == Training::kNone) return;
  m_trainer->cancel();
  trainingEnded();
  if (!m_session->model())
    m_session->setModelStatus(tr("training cancelled — Model → Train on This Study starts it again"));
  emit statusMessage(tr("Training cancelled"), kTransientStatusMs);
}

bool ModelController::saveModelAs(const QString& file) {
  const auto model = m_session->model();
  if (!model) {
    emit errorOccurred(tr("Cannot save the model"), tr("No intention model is loaded."));
    return false;
  }
  try {
    intent::SaveIntentionModel(*model, file.toStdString());  // atomic
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot save the model"), QString::fromUtf8(e.what()));
    return false;
  }
  emit statusMessage(tr("Intention model saved to %1").arg(file), 8000);
  return true;
}

void ModelController::unloadModel() {
  m_chosenFile.clear();
  m_origin = Origin::kNone;
  if (m_current.model) m_previous = m_current;
  m_current = {};
  m_session->setModel(nullptr, {});
  m_session->setModelStatus({});
  emit currentModelChanged();
  updateActions();
}

QString ModelController::modelInfo() const {
  const std::shared_ptr<const intent::IntentionModel> model = m_session->model();
  if (!model)
    return tr(
        "No intention model. Load one (Model → Load Model…) or train one on the open study "
        "(Model → Train on This Study).");
  const QLocale locale;
  QStringList lines;
  lines << (m_origin == Origin::kEvaluation ? tr("Model: %1").arg(m_session->modelSource())
                                            : tr("File: %1").arg(QDir::toNativeSeparators(m_session->modelSource())));
  switch (m_origin) {
    case Origin::kTrained:
      lines << tr("Source: trained here (Model → Train on This Study)");
      break;
    case Origin::kLoaded:
      lines << tr("Source: loaded from this file");
      break;
    case Origin::kDemo:
      lines << tr("Source: the demo study's model, trained once and kept in this file");
      break;
    case Origin::kEvaluation:
      lines << tr("Source: a fold of the evaluation in the Analysis dock (not saved)");
      break;
    case Origin::kNone:
      break;
  }
  const intent::Provenance& p = model->provenance;
  QStringList participants;
  for (const std::string& id : p.participants) participants << QString::fromStdString(id);
  // A long list as its ends and its length (labels like "key: value" need no plural).
  const QString who =
      participants.size() <= 12
          ? participants.join(QStringLiteral(", "))
          : QStringLiteral("%1 … %2 (%3)").arg(participants.front(), participants.back()).arg(participants.size());
  lines << tr("Study: %1").arg(QString::fromStdString(p.study)) << tr("Participants: %1").arg(who)
        << tr("Hands: %1").arg(QString::fromStdString(p.hands))
        << tr("Trained: %1").arg(QString::fromStdString(p.created));
  const study::LabelsProvenance& labels = p.labels;
  if (labels.version.empty() && labels.file.empty()) {
    lines << tr("Labels: not recorded");
  } else if (labels.version == "default") {
    lines << tr("Labels: the default labels (derived from the trigger)");
  } else {
    const QString version =
        labels.version.empty() ? QStringLiteral("labels.csv") : QString::fromStdString(labels.version);
    lines << tr("Labels: %1 (%2), SHA-256 %3%4")
                 .arg(version, QString::fromStdString(labels.file), QString::fromStdString(labels.sha256.substr(0, 16)),
                      labels.unsaved ? tr(", with unsaved edits") : QString());
  }
  lines << tr("Features: %1 · window %2 s · scoring %3 · AOI shapes %4")
               .arg(fromView(intent::ToString(model->feature_set)), locale.toString(model->window_s),
                    fromView(intent::ToString(model->scoring)), fromView(gaze::ToString(model->aoi_shapes)));
  const auto fit = [&](const QString& line, const intent::FitSummary& f) {
    return line.arg(f.sequences).arg(f.iterations).arg(f.converged ? tr("converged") : tr("not converged"));
  };
  lines << fit(tr("Pick model: sequences %1, EM iterations %2, %3"), p.pick)
        << fit(tr("Place model: sequences %1, EM iterations %2, %3"), p.place);
  lines << tr("Engine version: %1").arg(QString::fromStdString(p.engine_version));
  return lines.join(QLatin1Char('\n'));
}

void ModelController::showModelInfo() {
  auto* box = new QMessageBox(QMessageBox::Information, tr("Intention model"), modelInfo(), QMessageBox::Ok, m_window);
  box->setObjectName("modelInfoDialog");
  box->setTextFormat(Qt::PlainText);
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);  // the path can be copied
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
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
  if (m_saveAsAction != nullptr) m_saveAsAction->setEnabled(m_session->model() != nullptr);
}

}  // namespace intentscope::widgets
