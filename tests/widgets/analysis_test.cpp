// The Analysis dock (issue 20) on a small simulated study (5 participants,
// 3 trials per block): an evaluation run from the window reaches the end,
// its confusion matrix is the report's, a cell lists exactly the samples it
// counts, a double-clicked sample replays its trial and time with its fold's
// model, and Cancel stops a run within a second, leaving nothing shown. The
// Evaluate dialog itself is driven too (its widgets set, its button
// pressed), the panel shows every figure of the report, File → Export
// Report… exists, results go stale on a relabel and on a model change, the
// progress names folds as "fold k of n", and a hover over a figure repaints
// only the marks' outlines over the figure rendered once.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <iterator>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QCursor>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QPaintEvent>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTabWidget>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/eval/report.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/analysis/analysis_panel.h"
#include "widgets/analysis/evaluate_dialog.h"
#include "widgets/analysis/evaluation_runner.h"
#include "widgets/analysis/figure_view.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/labeling/label_document.h"
#include "widgets/mainwindow/analysis_controller.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

class AnalysisTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SimulationOptions options;
    options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
    options.participants = 5;
    options.trials_per_block = 3;
    const study::Study study = sim::SimulateStudy(options);
    dir_ = new fs::path(fs::temp_directory_path() / ("intentscope-analysis-" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    study::SaveStudy(study, study::DefaultLabels(study), *dir_);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }

  void SetUp() override {
    MainWindow::Options options;
    options.restoreSession = false;
    options.errorDialogs = false;
    options.trainDemoModel = false;
    window_ = std::make_unique<MainWindow>(options);
    window_->resize(1600, 1000);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->openStudyNow(QString::fromStdString(dir_->string())));
    ASSERT_TRUE(testing::WaitForAnalysis(*window_->session()));
  }

  /// The dialog's defaults, made quick: all features, users folds, one sweep window, 3 EM iterations.
  static EvaluationSettings QuickSettings() {
    EvaluateDialog dialog;
    EvaluationSettings settings = dialog.settings();
    settings.evaluation.feature_sets = {intent::FeatureSet::kAll};
    settings.evaluation.hands_validation = false;
    settings.evaluation.window_sweep_s = {0.3, 0.45};
    settings.evaluation.training.fit.n_iter = 3;
    return settings;
  }

  /// A report of the fixture's study with QuickSettings (the window's run:
  /// samples and fold models kept), computed once for the tests that only show one.
  static std::shared_ptr<const eval::Report> QuickReport() {
    static std::shared_ptr<const eval::Report> report;
    if (!report) {
      EvaluationSettings settings = QuickSettings();
      settings.evaluation.keep_samples = true;
      const study::LoadedStudy loaded = study::LoadStudy(*dir_);
      report = std::make_shared<const eval::Report>(
          eval::EvaluateStudy(loaded.study, loaded.labels, settings.evaluation, settings.features, {}));
    }
    return report;
  }

  static fs::path* dir_;
  std::unique_ptr<MainWindow> window_;
};

fs::path* AnalysisTest::dir_ = nullptr;

TEST_F(AnalysisTest, TheDialogsDefaultsAreTheEnginesAndItsChoicesReachTheOptions) {
  EvaluateDialog dialog;
  const eval::EvaluationOptions defaults;
  EvaluationSettings s = dialog.settings();
  EXPECT_EQ(s.evaluation.training.window_s, defaults.training.window_s);
  EXPECT_EQ(s.evaluation.training.scoring, defaults.training.scoring);
  EXPECT_EQ(s.evaluation.feature_sets.size(), intent::kAllFeatureSets.size());
  EXPECT_TRUE(s.evaluation.users_validation && s.evaluation.hands_validation);
  QVariantMap map = dialog.toMap();
  map["validation"] = "hands";
  map["scoring"] = "likelihood";
  map["sets"] = QStringList{"all"};
  map["sweep"] = false;
  dialog.fromMap(map);
  s = dialog.settings();
  EXPECT_FALSE(s.evaluation.users_validation);
  EXPECT_TRUE(s.evaluation.hands_validation);
  EXPECT_EQ(s.evaluation.training.scoring, intent::Scoring::kLikelihood);
  EXPECT_EQ(s.evaluation.feature_sets, std::vector<intent::FeatureSet>{intent::FeatureSet::kAll});
  EXPECT_TRUE(s.evaluation.window_sweep_s.empty());
}

TEST_F(AnalysisTest, AnEvaluationFillsTheDockAndACellLeadsToTheMomentItCounts) {
  AnalysisController* analysis = window_->analysis();
  QSignalSpy progress(analysis->runner(), &EvaluationRunner::progress);
  QSignalSpy finished(analysis->runner(), &EvaluationRunner::finished);
  analysis->evaluate(QuickSettings());
  ASSERT_TRUE(finished.wait(240000)) << window_->lastError().toStdString();
  ASSERT_FALSE(progress.isEmpty());
  EXPECT_GE(progress.back().at(0).toInt(), 990) << "progress reaches the end";
  // The engine's stages in the window's words: the features first, the folds' names as they are.
  EXPECT_TRUE(progress.front().at(1).toString().startsWith("computing features: "))
      << progress.front().at(1).toString().toStdString();
  QStringList stages;
  for (const QList<QVariant>& p : progress) stages << p.at(1).toString();
  eval::EvaluationStage training;
  training.kind = eval::EvaluationStage::Kind::kTraining;
  training.total = 5;
  EXPECT_TRUE(stages.contains(EvaluationRunner::describe(training))) << stages.join(" | ").toStdString();
  for (int k = 1; k <= 5; ++k)
    EXPECT_TRUE(stages.contains(QStringLiteral("all / users: fold %1 of 5 tested (users-%1)").arg(k)))
        << stages.join(" | ").toStdString();
  EXPECT_EQ(stages.back(), "hand-over detection done");

  AnalysisPanel* panel = analysis->panel();
  const auto report = panel->report();
  ASSERT_NE(report, nullptr);
  EXPECT_TRUE(analysis->dock()->isVisible());
  // What report.json says is what the matrix shows.
  const nlohmann::json json = eval::ReportToJson(*report);
  const auto& counts = json.at("confusion").at("counts");
  for (Eigen::Index t = 0; t < report->confusion_counts.rows(); ++t)
    for (Eigen::Index p = 0; p < report->confusion_counts.cols(); ++p)
      ASSERT_EQ(counts.at(static_cast<std::size_t>(t)).at(static_cast<std::size_t>(p)).get<double>(),
                report->confusion_counts(t, p));

  // The busiest off-diagonal cell (a confusion), clicked on the figure.
  const std::vector<int> rows = eval::ConfusionRows(*report);
  int bestRow = -1, bestCol = -1;
  double most = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (Eigen::Index c = 0; c < report->confusion_counts.cols(); ++c)
      if (c != rows[r] && report->confusion_counts(rows[r], c) > most) {
        most = report->confusion_counts(rows[r], c);
        bestRow = static_cast<int>(r);
        bestCol = static_cast<int>(c);
      }
  if (bestRow < 0) GTEST_SKIP() << "no confusion on this study";
  analysis->dock()->raise();
  panel->tabs()->setCurrentIndex(0);
  FigureView* matrix = panel->figure("confusion_matrix");
  QTest::qWait(50);
  const QRectF cell = matrix->elementRect(QStringLiteral("cell-%1-%2").arg(bestRow).arg(bestCol));
  ASSERT_FALSE(cell.isEmpty());
  QTest::mouseClick(matrix, Qt::LeftButton, {}, cell.center().toPoint());
  QTreeWidget* samples = panel->sampleList();
  ASSERT_GT(samples->topLevelItemCount(), 0);
  int frames = 0;
  for (int t = 0; t < samples->topLevelItemCount(); ++t)
    for (int c = 0; c < samples->topLevelItem(t)->childCount(); ++c)
      frames += samples->topLevelItem(t)->child(c)->text(2).remove(QLocale().groupSeparator()).toInt();
  EXPECT_EQ(frames, static_cast<int>(most)) << "the list holds exactly the samples the cell counts";

  // Every figure exports as the CLI writes it: SVG with its axis titles, a 300 dpi PNG, a vector PDF.
  const fs::path out = *dir_ / "exports";
  fs::create_directories(out);
  for (const char* suffix : {"svg", "png", "pdf"}) {
    const QString file = QString::fromStdString((out / (std::string("confusion.") + suffix)).string());
    const auto error = matrix->exportTo(file);
    ASSERT_FALSE(error) << error->toStdString();
    ASSERT_GT(fs::file_size(file.toStdString()), 1000u) << suffix;
  }
  std::ifstream svg(out / "confusion.svg");
  const std::string svgText((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(svgText.find("predicted class"), std::string::npos);
  EXPECT_NE(svgText.find("true class"), std::string::npos);
  const QImage png(QString::fromStdString((out / "confusion.png").string()));
  ASSERT_FALSE(png.isNull());
  EXPECT_NEAR(png.width(), 3.5 * 300, 2) << "one IEEE column at 300 dpi";
  EXPECT_GT(testing::GreyVariance(png, png.rect()), 100.0) << "not blank";
  std::ifstream pdf(out / "confusion.pdf", std::ios::binary);
  std::string head(5, '\0');
  pdf.read(head.data(), 5);
  EXPECT_EQ(head, "%PDF-");
  {  // the text is text: pdftotext (poppler-utils, install-deps.sh) reads the axis titles back
    const std::string command = "pdftotext '" + (out / "confusion.pdf").string() + "' - 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
    std::string text;
    char buffer[4096];
    while (pipe && std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) text += buffer;
    EXPECT_NE(text.find("predicted class"), std::string::npos) << text;
    EXPECT_NE(text.find("true class"), std::string::npos);
  }
  EXPECT_TRUE(matrix->exportTo("/nonexistent-dir/x.png").has_value()) << "an unwritable path is an error, not a crash";

  // Analysis → Export Report… writes what `evaluate --out` writes for this run.
  const fs::path reportDir = *dir_ / "report";
  ASSERT_FALSE(analysis->exportReport(QString::fromStdString(reportDir.string())));
  std::ifstream reportJson(reportDir / "report.json");
  const std::string reportText((std::istreambuf_iterator<char>(reportJson)), std::istreambuf_iterator<char>());
  EXPECT_EQ(reportText, eval::ReportToJson(*report).dump(1) + "\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(reportDir)) ++files;
  EXPECT_EQ(files, 2 + 3 * eval::ReportFigures(*report).size())
      << "report.json, report.md, and SVG, PNG, PDF per figure";

  // Double-click the first span: its trial, time and hand are replayed with its fold's model.
  QTreeWidgetItem* span = samples->topLevelItem(0)->child(0);
  const QString trial = samples->topLevelItem(0)->text(0);
  const double start = span->data(0, Qt::UserRole + 2).toDouble();
  samples->scrollToItem(span);
  const QRect rect = samples->visualItemRect(span);
  ASSERT_TRUE(samples->viewport()->rect().contains(rect.center()))
      << "span at " << rect.y() << " of a " << samples->viewport()->height() << " px list";
  QSignalSpy jumped(panel, &AnalysisPanel::jumpRequested);
  QSignalSpy replayed(analysis, &AnalysisController::replayRequested);
  // A double click is a press, a release, then the double-click event (the view
  // only reports a double click on the item the press was on).
  QTest::mouseClick(samples->viewport(), Qt::LeftButton, {}, rect.center());
  QTest::mouseDClick(samples->viewport(), Qt::LeftButton, {}, rect.center());
  ASSERT_EQ(jumped.size(), 1);
  ASSERT_EQ(replayed.size(), 1) << window_->lastError().toStdString();
  ASSERT_NE(window_->session()->trial(), nullptr);
  EXPECT_EQ(QString::fromStdString(window_->session()->trial()->info.id), trial);
  EXPECT_NEAR(window_->session()->clock()->time(), start, 1e-9);
  EXPECT_TRUE(window_->session()->modelSource().contains("fold")) << window_->session()->modelSource().toStdString();
  ASSERT_TRUE(testing::WaitForAnalysis(*window_->session()));
  EXPECT_NE(window_->session()->scores(), nullptr) << "the fold model's scores are shown";
}

TEST(EvaluationProgressTest, AFoldIsNamedAsFoldKOfN) {
  eval::EvaluationStage stage;
  stage.kind = eval::EvaluationStage::Kind::kFold;
  stage.features = intent::FeatureSet::kAoiTpa;
  stage.users = false;
  stage.done = 2;
  stage.total = 2;
  stage.fold = "hands-train-left";
  EXPECT_EQ(EvaluationRunner::describe(stage).toStdString(), "aoi+tpa / hands: fold 2 of 2 tested (hands-train-left)");
  EXPECT_EQ(eval::Describe(stage), "aoi+tpa / hands: fold 2 of 2 (hands-train-left)");
  stage.features = intent::FeatureSet::kAll;
  stage.users = true;
  stage.done = 3;
  stage.total = 5;
  stage.fold = "users-3";
  EXPECT_EQ(EvaluationRunner::describe(stage).toStdString(), "all / users: fold 3 of 5 tested (users-3)");
  EXPECT_EQ(eval::Describe(stage), "all / users: fold 3 of 5 (users-3)");
}

// Analysis → Evaluate Study… as a researcher uses it: the dialog's own
// widgets set (two feature sets, hands folds, Δt 0.30 s, the likelihood
// rule, no sweep) and its Evaluate button pressed; what runs is what they say.
TEST_F(AnalysisTest, TheEvaluateDialogDrivenByItsWidgetsRunsHandsFolds) {
  AnalysisController* analysis = window_->analysis();
  QSignalSpy progress(analysis->runner(), &EvaluationRunner::progress);
  QSignalSpy finished(analysis->runner(), &EvaluationRunner::finished);
  QAction* exportReport = window_->findChild<QAction*>("exportReportAction");
  ASSERT_NE(exportReport, nullptr);
  EXPECT_FALSE(exportReport->isEnabled()) << "nothing to export before an evaluation";

  // The dialog is modal (exec()): it is filled in from a timer while the action runs.
  bool driven = false;
  QString problem = QStringLiteral("the dialog never showed");
  QTimer poll;
  poll.setInterval(20);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* dialog = window_->findChild<EvaluateDialog*>("evaluateDialog");
    if (dialog == nullptr || !dialog->isVisible()) return;
    poll.stop();
    driven = true;
    problem.clear();
    for (const char* unticked : {"featureSet-aoi+gs", "featureSet-tpa+gs"}) {
      auto* box = dialog->findChild<QCheckBox*>(unticked);
      if (box == nullptr || !box->isChecked()) {
        problem = QStringLiteral("no ticked %1").arg(unticked);
        dialog->reject();
        return;
      }
      QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(4, box->height() / 2));
    }
    auto* validation = dialog->findChild<QComboBox*>("validationBox");
    validation->setCurrentIndex(validation->findData(QStringLiteral("hands")));
    auto* window = dialog->findChild<QDoubleSpinBox*>("windowBox");
    window->selectAll();
    QTest::keyClicks(window, QLocale().toString(0.30, 'f', 2));
    auto* scoring = dialog->findChild<QComboBox*>("scoringBox");
    scoring->setCurrentIndex(scoring->findData(QStringLiteral("likelihood")));
    auto* sweep = dialog->findChild<QCheckBox*>("sweepBox");
    QTest::mouseClick(sweep, Qt::LeftButton, {}, QPoint(4, sweep->height() / 2));
    QPushButton* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QTest::mouseClick(ok, Qt::LeftButton);
  });
  poll.start();
  QAction* evaluate = window_->findChild<QAction*>("evaluateStudyAction");
  ASSERT_NE(evaluate, nullptr);
  evaluate->trigger();  // returns when the dialog closes
  poll.stop();
  ASSERT_TRUE(driven && problem.isEmpty()) << problem.toStdString();
  ASSERT_TRUE(finished.wait(240000)) << window_->lastError().toStdString();

  ASSERT_FALSE(progress.isEmpty());
  EXPECT_GE(progress.back().at(0).toInt(), 990) << "progress reaches the end";
  QStringList stages;
  for (const QList<QVariant>& p : progress) stages << p.at(1).toString();
  for (const char* set : {"all", "aoi+tpa"}) {
    EXPECT_TRUE(stages.contains(QStringLiteral("%1 / hands: fold 1 of 2 tested (hands-train-right)").arg(set)))
        << stages.join(" | ").toStdString();
    EXPECT_TRUE(stages.contains(QStringLiteral("%1 / hands: fold 2 of 2 tested (hands-train-left)").arg(set)));
  }
  EXPECT_TRUE(stages.contains("all / users: fold 5 of 5 tested (users-5)")) << "the main run always runs";
  EXPECT_FALSE(stages.join(" ").contains("aoi+gs")) << "unticked sets do not run";
  EXPECT_FALSE(stages.join(" ").contains("window ")) << "no sweep";

  const auto report = analysis->panel()->report();
  ASSERT_NE(report, nullptr);
  EXPECT_NEAR(report->window_s, 0.30, 1e-9);
  EXPECT_EQ(report->scoring, intent::Scoring::kLikelihood);
  EXPECT_TRUE(report->window_sweep.empty());
  QStringList rows;
  for (const eval::AblationRow& row : report->ablation())
    rows << QStringLiteral("%1/%2").arg(QString::fromUtf8(intent::ToString(row.features).data()),
                                        QString::fromStdString(row.validation));
  EXPECT_EQ(rows, QStringList({"all/users", "all/hands", "aoi+tpa/hands"}));
  QTabWidget* tabs = analysis->panel()->tabs();
  EXPECT_FALSE(tabs->isTabEnabled(tabs->indexOf(analysis->panel()->figure("window_size")->parentWidget())))
      << "no sweep: the Window size tab is disabled";
  EXPECT_TRUE(exportReport->isEnabled()) << "File → Export Report… once there are results";

  // Another study (here: the same, opened again) clears the results and the export with them.
  ASSERT_TRUE(window_->openStudyNow(QString::fromStdString(dir_->string())));
  EXPECT_EQ(analysis->panel()->report(), nullptr);
  EXPECT_FALSE(exportReport->isEnabled());
}

TEST_F(AnalysisTest, TheFileMenuHasExportReportBesideExportFigure) {
  auto* file = window_->menuBar()->findChild<QMenu*>("fileMenu");
  auto* analysisMenu = window_->menuBar()->findChild<QMenu*>("analysisMenu");
  ASSERT_NE(file, nullptr);
  ASSERT_NE(analysisMenu, nullptr);
  const QList<QAction*> actions = file->actions();
  qsizetype figure = -1, report = -1;
  for (qsizetype i = 0; i < actions.size(); ++i) {
    if (actions[i]->objectName() == "exportFigureMenuAction") figure = i;
    if (actions[i]->objectName() == "exportReportAction") report = i;
  }
  ASSERT_GE(figure, 0);
  ASSERT_GE(report, 0) << "File → Export Report…";
  EXPECT_EQ(report, figure + 1) << "beside Export Figure…";
  EXPECT_EQ(actions[report]->text(), "E&xport Report…");
  EXPECT_FALSE(actions[report]->isEnabled()) << "no analysis yet";
  for (const QAction* a : analysisMenu->actions()) EXPECT_NE(a->objectName(), "exportReportAction");
}

TEST_F(AnalysisTest, ThePanelShowsEveryFigureTheReportHas) {
  const auto report = QuickReport();
  ASSERT_FALSE(report->window_sweep.empty()) << "every tab has its figures";
  AnalysisPanel panel;
  panel.setReport(report);
  const std::vector<eval::NamedChart> charts = eval::ReportCharts(*report);
  for (const eval::NamedChart& chart : charts) {
    const FigureView* view = panel.figure(QString::fromStdString(chart.name));
    ASSERT_NE(view, nullptr) << chart.name << " is not shown";
    EXPECT_EQ(view->svg(), eval::RenderSvg(chart.chart, chart.style)) << chart.name << ": the report's own figure";
  }
  QStringList shown;
  for (const FigureSource& source : panel.figureSources())
    if (!source.stem.startsWith("compare_")) shown << source.stem;
  EXPECT_EQ(shown.size(), static_cast<qsizetype>(charts.size())) << shown.join(", ").toStdString();
  QWidget* page = panel.figure("ablation_f1");
  while (page != nullptr && panel.tabs()->indexOf(page) < 0) page = page->parentWidget();
  ASSERT_NE(page, nullptr);
  EXPECT_EQ(panel.tabs()->tabText(panel.tabs()->indexOf(page)), "Ablation");
  EXPECT_TRUE(page->isAncestorOf(panel.figure("ablation_predictability"))) << "both on the Ablation tab";
}

// Relabeling changes no feature (issue 20): the training after an in-app
// evaluation takes the evaluation's feature tables from memory — it reads no
// cache file and computes nothing, so it costs only its fits.
TEST_F(AnalysisTest, ATrainingAfterAnEvaluationReusesItsFeatureTables) {
  const std::string pid = std::to_string(::getpid());
  const fs::path cache = fs::temp_directory_path() / ("intentscope-analysis-cache-" + pid);
  const fs::path elsewhere = fs::temp_directory_path() / ("intentscope-analysis-no-cache-" + pid);
  fs::remove_all(cache);
  fs::remove_all(elsewhere);
  EvaluationSettings settings = QuickSettings();
  settings.featureCacheDir = cache;
  AnalysisController* analysis = window_->analysis();
  QSignalSpy evaluated(analysis->runner(), &EvaluationRunner::finished);
  analysis->evaluate(settings);
  ASSERT_TRUE(evaluated.wait(120000));

  ModelTrainer* trainer = window_->models()->trainer();
  trainer->setFeatureCacheDir(elsewhere);  // a cache the tables could only come from by computing them
  intent::TrainingOptions quick;
  quick.fit.n_iter = 3;
  trainer->setOptions(quick);
  const int hits = trainer->tableMemory()->hits();
  QSignalSpy trained(trainer, &ModelTrainer::finished);
  QSignalSpy progress(trainer, &ModelTrainer::progress);
  trainer->train(window_->session()->study(), window_->session()->labels(),
                 QString::fromStdString((elsewhere / "model.json").string()), "the test study");
  ASSERT_TRUE(trained.wait(120000));
  EXPECT_EQ(trainer->tableMemory()->hits(), hits + 1);
  for (const QList<QVariant>& step : progress)
    EXPECT_FALSE(step.at(2).toString().contains("computing features")) << step.at(2).toString().toStdString();
  EXPECT_FALSE(fs::exists(elsewhere) && std::distance(fs::directory_iterator(elsewhere), fs::directory_iterator()) > 1)
      << "nothing but the model is written: no feature cache file";
  fs::remove_all(cache);
  fs::remove_all(elsewhere);
}

TEST_F(AnalysisTest, AModelChangeMarksTheAnalysisStaleAsARelabelDoes) {
  AnalysisPanel* panel = window_->analysis()->panel();
  const auto report = QuickReport();
  panel->setReport(report);
  ASSERT_FALSE(panel->isStale());
  // Replaying a sample with a fold's scores is no change of the researcher's model.
  ASSERT_FALSE(report->fold_models.empty());
  window_->models()->useEvaluationModel(std::make_shared<const intent::IntentionModel>(report->fold_models[0]),
                                        "users fold 1");
  EXPECT_FALSE(panel->isStale());

  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  ASSERT_TRUE(window_->loadModel(QString::fromStdString(sim.modelFile.string())));
  EXPECT_TRUE(panel->isStale()) << "a loaded model";
  const auto* banner = panel->findChild<QLabel*>("analysisBanner");
  ASSERT_NE(banner, nullptr);
  EXPECT_TRUE(banner->text().contains("the model changed since")) << banner->text().toStdString();

  panel->setReport(report);
  window_->models()->unloadModel();
  EXPECT_TRUE(panel->isStale()) << "an unloaded model";

  panel->setReport(report);
  ASSERT_FALSE(panel->isStale());
  LabelDocument* labels = window_->session()->labelDocument();
  ASSERT_FALSE(labels->labels().empty());
  const QString trial = QString::fromStdString(labels->labels().front().trial);
  std::vector<study::Segment> segments = labels->trialSegments(trial);
  segments.front().end -= 0.05;  // a relabel: one boundary moved
  ASSERT_FALSE(labels->edit(trial, segments, "move a boundary"));
  EXPECT_TRUE(panel->isStale()) << "a label edit";
  EXPECT_TRUE(banner->text().contains("the labels changed since")) << banner->text().toStdString();
}

// The figure is rendered once; a hover repaints the old and the new mark's
// outline only, and what the view shows is the figure as QtSvg draws it.
TEST(FigureViewTest, AHoverRepaintsOnlyTheOutlinesOverTheFigureRenderedOnce) {
  eval::Heatmap map;
  map.title = "Confusion";
  map.row_labels = map.col_labels = {"a", "b", "c"};
  map.values = Eigen::MatrixXd::Identity(3, 3) * 0.8 + Eigen::MatrixXd::Constant(3, 3, 0.1);
  FigureView view;
  // Away from the pointer: a real pointer over the view would hover a mark of its own.
  QCursor::setPos(0, 0);
  view.move(300, 200);
  view.resize(640, 480);
  view.setChart({"confusion_matrix", map, eval::FigureStyle{}});
  view.setHitIds({"cell-0-0", "cell-0-1", "cell-2-2"});
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  QTest::qWait(50);

  // What rendering the SVG straight into the view's area draws.
  const auto reference = [&view] {
    QSvgRenderer renderer(QByteArray::fromStdString(view.svg()));
    const QSizeF size = renderer.viewBoxF().size().scaled(QSizeF(view.size()), Qt::KeepAspectRatio);
    QImage image(view.size(), QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderer.render(&painter,
                    QRectF(QPointF((view.width() - size.width()) / 2, (view.height() - size.height()) / 2), size));
    return image;
  };
  // Two rasterizations of one figure may round a blend differently by a level.
  const auto apart = [](QRgb p, QRgb q) {
    return std::abs(qRed(p) - qRed(q)) > 2 || std::abs(qGreen(p) - qGreen(q)) > 2 || std::abs(qBlue(p) - qBlue(q)) > 2;
  };
  const auto differing = [&apart](const QImage& a, const QImage& b, const QRect& outside = {}) {
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x)
        if (!outside.contains(x, y) && apart(a.pixel(x, y), b.pixel(x, y))) ++n;
    return n;
  };
  const QImage plain = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(plain.size(), view.size());
  EXPECT_EQ(differing(plain, reference()), 0) << "the cached figure is the figure";

  struct PaintLog : QObject {
    QRegion painted;
    bool eventFilter(QObject*, QEvent* e) override {
      if (e->type() == QEvent::Paint) painted += static_cast<QPaintEvent*>(e)->region();
      return false;
    }
  } log;
  view.installEventFilter(&log);
  const auto hover = [&view](const QString& id) {
    const QPoint at = view.elementRect(id).center().toPoint();
    QMouseEvent move(QEvent::MouseMove, at, view.mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
    QTest::qWait(50);
  };
  const auto outline = [&view](const QString& id) {
    return view.elementRect(id).adjusted(-3, -3, 3, 3).toAlignedRect();
  };
  hover("cell-0-0");
  ASSERT_FALSE(log.painted.isEmpty());
  EXPECT_TRUE((log.painted - QRegion(outline("cell-0-0"))).isEmpty())
      << "painted " << log.painted.boundingRect().width() << "×" << log.painted.boundingRect().height() << " px of a "
      << view.width() << "×" << view.height() << " view";
  const QImage hovered = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  EXPECT_EQ(differing(hovered, plain, outline("cell-0-0")), 0) << "only the outline changes";
  EXPECT_GT(differing(hovered, plain), 0) << "the outline is drawn";

  log.painted = QRegion();
  hover("cell-2-2");
  EXPECT_TRUE((log.painted - QRegion(outline("cell-0-0")) - QRegion(outline("cell-2-2"))).isEmpty())
      << "the old and the new outline only";
  EXPECT_TRUE(log.painted.intersects(outline("cell-0-0"))) << "the old outline is erased";
  view.removeEventFilter(&log);

  // A new size or figure is rendered anew, not the cached one stretched.
  view.resize(500, 500);
  QTest::qWait(50);
  QMouseEvent away(QEvent::MouseMove, QPointF(1, 1), view.mapToGlobal(QPointF(1, 1)), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(&view, &away);
  QTest::qWait(50);
  EXPECT_EQ(differing(view.grab().toImage().convertToFormat(QImage::Format_RGB32), reference()), 0);
  map.values = Eigen::MatrixXd::Constant(3, 3, 1.0 / 3);
  view.setChart({"confusion_matrix", map, eval::FigureStyle{}});
  QTest::qWait(50);
  EXPECT_EQ(differing(view.grab().toImage().convertToFormat(QImage::Format_RGB32), reference()), 0);
}

TEST_F(AnalysisTest, CancelStopsWithinASecondAndShowsNothingOfTheRun) {
  AnalysisController* analysis = window_->analysis();
  QSignalSpy progress(analysis->runner(), &EvaluationRunner::progress);
  QSignalSpy cancelled(analysis->runner(), &EvaluationRunner::cancelled);
  QSignalSpy finished(analysis->runner(), &EvaluationRunner::finished);
  EvaluationSettings settings = QuickSettings();
  settings.evaluation.training.fit.n_iter = 50;
  analysis->evaluate(settings);
  ASSERT_TRUE(QTest::qWaitFor([&] { return progress.size() > 3; }, 60000));
  QElapsedTimer timer;
  timer.start();
  analysis->cancel();
  EXPECT_EQ(cancelled.size(), 1);
  EXPECT_FALSE(analysis->runner()->isBusy());
  EXPECT_TRUE(QTest::qWaitFor([&] { return !analysis->runner()->hasRunningWorker(); }, 1000))
      << "the worker still runs " << timer.elapsed() << " ms after Cancel";
  QTest::qWait(100);
  EXPECT_TRUE(finished.isEmpty());
  EXPECT_EQ(analysis->panel()->report(), nullptr);
  // The worker itself has stopped: a new run is not held up by it.
  analysis->evaluate(QuickSettings());
  QSignalSpy again(analysis->runner(), &EvaluationRunner::finished);
  ASSERT_TRUE(again.wait(240000));
}

}  // namespace
}  // namespace intentscope::widgets
