#include "widgets/mainwindow/analysis_controller.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QMainWindow>
#include <QMenu>
#include <QProgressDialog>

#include <QFileInfo>
#include <QLocale>

#include "engine/study/label_versions.h"
#include "widgets/analysis/analysis_panel.h"
#include "widgets/analysis/compare_dialog.h"
#include "widgets/analysis/compare_panel.h"
#include "widgets/analysis/compare_runner.h"
#include "widgets/analysis/evaluate_dialog.h"
#include "widgets/analysis/evaluation_runner.h"
#include "widgets/figures/report_files.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/labeling/label_document.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

// The users fold of `report` whose model tested the participant of `trialId`
// (its fold_models index), if the report kept its fold models.
std::optional<std::size_t> foldTesting(const eval::Report& report, const study::Study& study, const QString& trialId) {
  const study::Trial* trial = study.FindTrial(trialId.toStdString());
  if (trial == nullptr) return std::nullopt;
  for (std::size_t k = 0; k < report.fold_test_participants.size() && k < report.fold_models.size(); ++k) {
    const auto& tested = report.fold_test_participants[k];
    if (std::find(tested.begin(), tested.end(), trial->info.participant) != tested.end()) return k;
  }
  return std::nullopt;
}

}  // namespace

AnalysisController::AnalysisController(ReplaySession* session, ModelController* models, QMainWindow* window,
                                       Options options)
    : QObject(window),
      m_session(session),
      m_models(models),
      m_window(window),
      m_options(options),
      m_panel(new AnalysisPanel(window)),
      m_dock(new QDockWidget(tr("Analysis"), window)),
      m_runner(new EvaluationRunner(this)),
      m_compareRunner(new CompareRunner(this)) {
  m_panel->setObjectName("analysisPanel");
  m_dock->setObjectName("analysisDock");
  m_dock->setWidget(m_panel);
  m_dock->hide();                                                // shown with the first results
  m_runner->setTableMemory(m_models->trainer()->tableMemory());  // one set of tables for training and evaluation
  connect(m_runner, &EvaluationRunner::progress, this, &AnalysisController::progress);
  connect(m_runner, &EvaluationRunner::finished, this, [this](std::shared_ptr<const eval::Report> report) {
    ended();
    m_panel->setReport(std::move(report));
    if (m_exportAction != nullptr) m_exportAction->setEnabled(true);
    m_dock->show();
    m_dock->raise();
    emit statusMessage(tr("Evaluation finished: results in the Analysis dock"), 8000);
  });
  connect(m_runner, &EvaluationRunner::failed, this, [this](const QString& message) {
    ended();
    emit errorOccurred(tr("Cannot evaluate the study"), message);
  });
  connect(m_runner, &EvaluationRunner::cancelled, this, [this] {
    ended();
    emit statusMessage(tr("Evaluation cancelled"), 8000);
  });
  connect(m_compareRunner, &CompareRunner::progress, this, &AnalysisController::progress);
  connect(m_compareRunner, &CompareRunner::finished, this, [this](std::shared_ptr<const CompareResult> result) {
    ended();
    m_panel->comparePanel()->setResult(std::move(result));
    m_dock->show();
    m_dock->raise();
    m_panel->tabs()->setCurrentWidget(m_panel->comparePanel());
    emit statusMessage(tr("Comparison finished: results in the Analysis dock's Compare tab"), 8000);
  });
  connect(m_compareRunner, &CompareRunner::failed, this, [this](const QString& message) {
    ended();
    emit errorOccurred(tr("Cannot compare"), message);
  });
  connect(m_compareRunner, &CompareRunner::cancelled, this, [this] {
    ended();
    emit statusMessage(tr("Comparison cancelled"), 8000);
  });
  connect(m_panel->comparePanel(), &ComparePanel::jumpRequested, this,
          [this](const QString& trial, double seconds, Hand hand) { compareJump(trial, seconds, Index(hand)); });
  connect(m_panel, &AnalysisPanel::jumpRequested, this,
          [this](const QString& trial, double seconds, Hand hand) { jump(trial, seconds, Index(hand)); });
  // Results are kept until the labels or the researcher's model change, then
  // marked stale (issue 20). An evaluation trains its own fold models, but a
  // new model (a load, a training after a relabel) means the researcher has
  // moved on from the state the results describe. Replaying a sample with a
  // fold's scores is not such a change (useEvaluationModel does not signal it).
  connect(m_session->labelDocument(), &LabelDocument::changed, this, [this] {
    m_panel->setStale(tr("the labels changed since"));
    m_panel->comparePanel()->setStale(tr("the labels changed since"));
  });
  connect(m_models, &ModelController::currentModelChanged, this, [this] {
    m_panel->setStale(tr("the model changed since"));
    m_panel->comparePanel()->setStale(tr("the model changed since"));
  });
  connect(m_session, &ReplaySession::studyChanged, this, [this] {
    cancel();
    m_panel->setReport(nullptr);
    m_panel->comparePanel()->setResult(nullptr);
    if (m_exportAction != nullptr) m_exportAction->setEnabled(false);
  });
}

void AnalysisController::populateMenu(QMenu* menu) {
  m_evaluateAction = menu->addAction(tr("&Evaluate Study…"), this, &AnalysisController::chooseAndEvaluate);
  m_evaluateAction->setObjectName("evaluateStudyAction");
  m_compareAction = menu->addAction(tr("Co&mpare…"), this, &AnalysisController::chooseAndCompare);
  m_compareAction->setObjectName("compareAction");
  m_cancelAction = menu->addAction(tr("&Cancel Evaluation"), this, &AnalysisController::cancel);
  m_cancelAction->setObjectName("cancelEvaluationAction");
  m_cancelAction->setEnabled(false);
  menu->addSeparator();
  menu->addAction(m_dock->toggleViewAction());
}

void AnalysisController::populateFileMenu(QMenu* menu) {
  m_exportAction = menu->addAction(tr("E&xport Report…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(m_window, tr("Export the report into"));
    if (dir.isEmpty()) return;
    if (const auto error = exportReport(dir)) emit errorOccurred(tr("Cannot export the report"), *error);
  });
  m_exportAction->setObjectName("exportReportAction");
  m_exportAction->setEnabled(m_panel->report() != nullptr);
}

void AnalysisController::chooseAndEvaluate() {
  if (!m_session->study()) {
    emit errorOccurred(tr("Cannot evaluate"), tr("Open a study first (File → Open Study…)."));
    return;
  }
  EvaluateDialog dialog(m_window);
  if (m_options.lastOptions != nullptr) dialog.fromMap(*m_options.lastOptions);
  if (dialog.exec() != QDialog::Accepted) return;
  if (m_options.lastOptions != nullptr) *m_options.lastOptions = dialog.toMap();
  evaluate(dialog.settings());
}

void AnalysisController::evaluate(const EvaluationSettings& settings) {
  if (!m_session->study()) return;
  m_runner->run(m_session->study(), m_session->labels(), settings);
  showProgress(tr("Evaluate Study"));
  emit statusMessage(tr("Evaluating %1…").arg(QString::fromStdString(m_session->study()->name)), 0);
}

void AnalysisController::showProgress(const QString& title) {
  m_evaluateAction->setEnabled(false);
  if (m_compareAction != nullptr) m_compareAction->setEnabled(false);
  m_cancelAction->setEnabled(true);
  m_progressTitle = title;
  if (!m_options.dialogs) return;
  m_progress = new QProgressDialog(title + QStringLiteral("…"), tr("Cancel"), 0, 1000, m_window);
  m_progress->setObjectName("evaluateProgress");
  m_progress->setWindowTitle(title);
  m_progress->setWindowModality(Qt::NonModal);  // the replay stays usable
  m_progress->setAutoClose(false);
  m_progress->setAutoReset(false);
  m_progress->setMinimumDuration(0);
  m_progress->setAttribute(Qt::WA_DeleteOnClose);
  connect(m_progress, &QProgressDialog::canceled, this, &AnalysisController::cancel);
  m_progress->show();
}

void AnalysisController::chooseAndCompare() {
  if (!m_session->study()) {
    emit errorOccurred(tr("Cannot compare"), tr("Open a study first (File → Open Study…)."));
    return;
  }
  CompareDialog::Offer offer;
  offer.currentModel =
      m_models->currentModel().model ? QFileInfo(m_models->currentModel().source).fileName() : QString();
  offer.previousModel =
      m_models->previousModel().model ? QFileInfo(m_models->previousModel().source).fileName() : QString();
  try {
    for (const study::LabelVersion& v : study::ListLabelVersions(m_session->directory().toStdString()))
      offer.labelVersions << QString::fromStdString(v.name);
  } catch (const std::exception&) {
    // An unreadable manifest: no versions to offer (the study dock reports it).
  }
  CompareDialog dialog(offer, m_window);
  if (dialog.exec() != QDialog::Accepted) return;
  auto a = resolve(dialog.choice(0), QStringLiteral("A"));
  auto b = a ? resolve(dialog.choice(1), QStringLiteral("B")) : std::nullopt;
  if (a && b) compare(std::move(*a), std::move(*b));
}

std::optional<CompareSide> AnalysisController::resolve(const CompareChoice& choice, const QString& letter) {
  CompareSide side;
  using Kind = CompareChoice::Kind;
  try {
    switch (choice.kind) {
      case Kind::kCurrentModel:
      case Kind::kPreviousModel: {
        const auto named = choice.kind == Kind::kCurrentModel ? m_models->currentModel() : m_models->previousModel();
        if (!named.model) throw std::runtime_error(tr("there is no such model").toStdString());
        side.model = named.model;
        side.name = choice.kind == Kind::kCurrentModel
                        ? tr("current model %1").arg(QFileInfo(named.source).fileName())
                        : tr("previous model %1").arg(QFileInfo(named.source).fileName());
        break;
      }
      case Kind::kModelFile:
        side.model =
            std::make_shared<const intent::IntentionModel>(intent::LoadIntentionModel(choice.modelFile.toStdString()));
        side.name = tr("model %1").arg(QFileInfo(choice.modelFile).fileName());
        break;
      case Kind::kCrossValidation:
        side.kind = CompareSide::Kind::kCrossValidation;
        side.labels = choice.labelVersion.isEmpty()
                          ? m_session->labels()
                          : study::LoadLabelVersion(m_session->directory().toStdString(),
                                                    choice.labelVersion.toStdString(), *m_session->study());
        side.windowS = choice.windowS;
        side.scoring = choice.scoring;
        side.name =
            (choice.labelVersion.isEmpty() ? tr("labels as edited") : tr("labels “%1”").arg(choice.labelVersion)) +
            tr(", users CV, Δt %1 s, %2")
                .arg(QLocale().toString(choice.windowS, 'f', 2),
                     QString::fromUtf8(intent::ToString(choice.scoring).data()));
        break;
    }
  } catch (const std::exception& e) {
    emit errorOccurred(tr("Cannot compare"), tr("Side %1: %2").arg(letter, QString::fromUtf8(e.what())));
    return std::nullopt;
  }
  return side;
}

void AnalysisController::compare(CompareSide a, CompareSide b) {
  if (!m_session->study()) return;
  EvaluationSettings settings;
  if (m_options.lastOptions != nullptr) {
    EvaluateDialog defaults(nullptr);  // the Evaluate dialog's last options: features, AOI geometry, seed
    defaults.fromMap(*m_options.lastOptions);
    settings = defaults.settings();
  }
  m_compareRunner->run(m_session->study(), m_session->labels(), settings, std::move(a), std::move(b));
  showProgress(tr("Compare"));
  emit statusMessage(tr("Comparing on %1…").arg(QString::fromStdString(m_session->study()->name)), 0);
}

void AnalysisController::compareJump(const QString& trialId, double seconds, int hand) {
  const auto result = m_panel->comparePanel()->result();
  const auto study = m_session->study();
  if (!result || !study) return;
  // B's scores: its model, or the fold model of its cross-validation that tested the participant.
  if (result->models[1]) {
    m_models->useEvaluationModel(result->models[1], tr("side B of the comparison"));
  } else if (const auto& report = result->reports[1]) {
    if (const auto k = foldTesting(*report, *study, trialId))
      m_models->useEvaluationModel(std::make_shared<const intent::IntentionModel>(report->fold_models[*k]),
                                   tr("users fold %1 of side B of the comparison").arg(*k + 1));
  }
  emit replayRequested(trialId, seconds, hand);
}

void AnalysisController::progress(int permille, const QString& stage) {
  if (m_progress) {
    m_progress->setValue(permille);
    m_progress->setLabelText(tr("%1: %2").arg(m_progressTitle, stage));
  }
  if (stage != m_lastStage) {
    m_lastStage = stage;
    emit statusMessage(tr("%1: %2 (%3 %)").arg(m_progressTitle, stage).arg(permille / 10), 0);
  }
}

void AnalysisController::cancel() {
  m_runner->cancel();
  m_compareRunner->cancel();
}

std::optional<QString> AnalysisController::exportReport(const QString& dir) {
  const auto report = m_panel->report();
  if (!report) return tr("There are no results to export: Analysis → Evaluate Study… first.");
  try {
    const auto written = figures::WriteReportFiles(*report, dir.toStdString());
    emit statusMessage(tr("Wrote %1 files to %2").arg(written.size()).arg(dir), 8000);
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return std::nullopt;
}

void AnalysisController::ended() {
  if (m_progress) m_progress->close();
  if (m_evaluateAction != nullptr) m_evaluateAction->setEnabled(true);
  if (m_compareAction != nullptr) m_compareAction->setEnabled(true);
  if (m_cancelAction != nullptr) m_cancelAction->setEnabled(false);
  m_lastStage.clear();
}

void AnalysisController::jump(const QString& trialId, double seconds, int hand) {
  const auto report = m_panel->report();
  const auto study = m_session->study();
  if (!report || !study) return;
  // The scores that decided the sample: the model of the users fold that tested its participant.
  if (const auto k = foldTesting(*report, *study, trialId))
    m_models->useEvaluationModel(
        std::make_shared<const intent::IntentionModel>(report->fold_models[*k]),
        tr("users fold %1 of the evaluation (tested %2)")
            .arg(*k + 1)
            .arg(QString::fromStdString(study->FindTrial(trialId.toStdString())->info.participant)));
  emit replayRequested(trialId, seconds, hand);
}

}  // namespace intentscope::widgets
