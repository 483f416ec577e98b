// The Analysis dock (issue 20) on a small simulated study (5 participants,
// 3 trials per block): an evaluation run from the window reaches the end,
// its confusion matrix is the report's, a cell lists exactly the samples it
// counts, a double-clicked sample replays its trial and time with its fold's
// model, and Cancel stops a run within a second, leaving nothing shown.

#include <cstdio>
#include <fstream>
#include <memory>
#include <iterator>

#include <QDockWidget>
#include <QImage>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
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
#include "widgets/mainwindow/analysis_controller.h"
#include "widgets/mainwindow/main_window.h"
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
  EXPECT_TRUE(stages.contains("all / users: fold users-5 tested")) << stages.join(" | ").toStdString();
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
