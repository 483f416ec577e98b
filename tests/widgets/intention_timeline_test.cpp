// The log-likelihood timeline fed by the engine's intention estimation, and
// where its model comes from: a file, training on the open study, errors.

#include <fstream>

#include <unistd.h>

#include <QAction>
#include <QLineSeries>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSignalSpy>
#include <QStatusBar>
#include <gtest/gtest.h>

#include "engine/features/feature_extractor.h"
#include "engine/intent/window_classifier.h"
#include "tests/support/gui_test.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/intent/model_files.h"
#include "widgets/intent/model_trainer.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/replay/trial_features.h"
#include "widgets/replay/trial_scores.h"
#include "widgets/timeline/likelihood_model.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

class IntentionTimelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    m_models = std::filesystem::temp_directory_path() / ("intentscope-models-" + std::to_string(::getpid()));
    std::filesystem::remove_all(m_models);
  }
  void TearDown() override { std::filesystem::remove_all(m_models); }

  /// A shown window on the tiny simulated study, first trial selected.
  std::unique_ptr<MainWindow> OpenWindow() { return testing::OpenTinyStudyWindow(m_models); }

  /// The engine's scores of `trial` for `hand`: what `intentscope-cli predict` computes.
  static Eigen::MatrixXd EngineScores(const intent::IntentionModel& model, const study::Study& study,
                                      const study::Trial& trial, Hand hand) {
    features::FeatureOptions options;
    options.aoi.shapes = model.aoi_shapes;
    features::FeatureExtractor extractor(study.scene, study.frame_rate, options);
    const std::array<features::FeatureTable, 2> tables = extractor.ComputeBothHands(trial);
    const intent::CandidateLayout layout = intent::CandidateLayout::Create(
        study.scene, hand, tables[Index(hand)].columns, model.other_hand_as_place_target);
    return intent::WindowClassifier(model, layout, study.frame_rate).ScoreAll(tables[Index(hand)].values);
  }

  static void ExpectLikelihoodsEqual(const LikelihoodModel& shown, const Eigen::MatrixXd& expected, double threshold) {
    ASSERT_EQ(shown.scores().size(), static_cast<std::size_t>(expected.cols()));
    ASSERT_EQ(shown.predicted().size(), static_cast<std::size_t>(expected.rows()));
    for (Eigen::Index c = 0; c < expected.cols(); ++c)
      for (Eigen::Index f = 0; f < expected.rows(); ++f)
        ASSERT_EQ(shown.scores()[static_cast<std::size_t>(c)][static_cast<std::size_t>(f)], expected(f, c))
            << "candidate " << c << " frame " << f;
    int predicted = 0;
    for (Eigen::Index f = 0; f < expected.rows(); ++f) {
      const int best = intent::Predict(expected.row(f).transpose(), threshold);
      ASSERT_EQ(shown.predicted()[static_cast<std::size_t>(f)], best) << "frame " << f;
      predicted += best != intent::kNoCandidate;
    }
    EXPECT_GT(predicted, 0) << "the model never predicts anything on this trial";
  }

  std::filesystem::path m_models;
};

TEST_F(IntentionTimelineTest, ShowsWhyTheLikelihoodPlotIsEmptyWithoutAModel) {
  auto window = OpenWindow();
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  TimelinePlot* plot = window->timelines()->plot(TimelinePanel::kLikelihood);
  EXPECT_TRUE(plot->lineSeries().isEmpty());
  EXPECT_TRUE(plot->placeholder().contains("no intention model")) << plot->placeholder().toStdString();
  EXPECT_TRUE(plot->placeholder().contains("Load Model")) << plot->placeholder().toStdString();
}

TEST_F(IntentionTimelineTest, LikelihoodPlotShowsTheEnginesScoresOfTheTrial) {
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  auto window = OpenWindow();
  ASSERT_TRUE(window->selectTrial("P01-handover_rl-01"));
  ASSERT_TRUE(window->loadModel(QString::fromStdString(sim.modelFile.string()))) << window->lastError().toStdString();
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  ASSERT_NE(window->session()->scores(), nullptr) << window->session()->analysisError().toStdString();

  const intent::IntentionModel model = intent::LoadIntentionModel(sim.modelFile);
  const study::Study& study = *window->session()->study();
  const study::Trial& trial = *window->session()->trial();
  for (HandSelection selection : {HandSelection::kRight, HandSelection::kLeft}) {
    window->setHandSelection(selection);
    const Hand hand = window->session()->shownHand();
    SCOPED_TRACE(ToString(hand).data());
    ExpectLikelihoodsEqual(*window->session()->likelihoods(), EngineScores(model, study, trial, hand), model.threshold);
    // One curve per candidate (13 in the paper's scene), the threshold, the predicted-label band.
    TimelinePlot* plot = window->timelines()->plot(TimelinePanel::kLikelihood);
    EXPECT_EQ(plot->lineSeries().size(), window->session()->likelihoods()->candidates().size());
    EXPECT_EQ(plot->lineSeries().size(), 13);
    EXPECT_EQ(plot->threshold().value_or(-1.0), model.threshold);
    EXPECT_TRUE(plot->placeholder().isEmpty());
    EXPECT_EQ(window->session()->likelihoods()->candidates().front(), "pick a0");
  }
}

TEST_F(IntentionTimelineTest, AModelOfExactShapeAoisIsScoredOnExactShapeFeatures) {
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  intent::IntentionModel exact = intent::LoadIntentionModel(sim.modelFile);
  exact.aoi_shapes = gaze::AoiShapes::kExact;
  const std::filesystem::path file =
      m_models.parent_path() / ("intentscope-exact-model-" + std::to_string(::getpid()) + ".json");
  intent::SaveIntentionModel(exact, file);
  auto window = OpenWindow();
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  EXPECT_EQ(window->session()->features()->aoiShapes(), gaze::AoiShapes::kBoundingBoxes);  // no model yet
  ASSERT_TRUE(window->loadModel(QString::fromStdString(file.string()))) << window->lastError().toStdString();
  std::filesystem::remove(file);
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  ASSERT_NE(window->session()->scores(), nullptr) << window->session()->analysisError().toStdString();
  EXPECT_EQ(window->session()->features()->aoiShapes(), gaze::AoiShapes::kExact);
  const Hand hand = window->session()->shownHand();
  ExpectLikelihoodsEqual(*window->session()->likelihoods(),
                         EngineScores(exact, *window->session()->study(), *window->session()->trial(), hand),
                         exact.threshold);
  // Back to a bounding-box model: the features follow.
  ASSERT_TRUE(window->loadModel(QString::fromStdString(sim.modelFile.string())));
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  EXPECT_EQ(window->session()->features()->aoiShapes(), gaze::AoiShapes::kBoundingBoxes);
}

TEST_F(IntentionTimelineTest, ABadModelFileIsReportedNamingFileAndFieldAndThePreviousModelKept) {
  INTENTSCOPE_REQUIRE_GL();  // without OpenGL the 3D view's failure dialog comes first
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  auto window = OpenWindow();
  ASSERT_TRUE(window->loadModel(QString::fromStdString(sim.modelFile.string())));
  const std::shared_ptr<const intent::IntentionModel> before = window->session()->model();
  ASSERT_NE(before, nullptr);

  // A model file with one field broken (what a hand edit might do).
  std::ifstream in(sim.modelFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string field = "\"feature_set\": \"all\"";
  ASSERT_NE(text.find(field), std::string::npos) << "model JSON layout changed";
  text.replace(text.find(field), field.size(), "\"feature_set\": \"gaze-only\"");
  const std::filesystem::path bad =
      m_models.parent_path() / ("intentscope-bad-model-" + std::to_string(::getpid()) + ".json");
  std::ofstream(bad) << text;

  EXPECT_FALSE(window->loadModel(QString::fromStdString(bad.string())));
  auto* dialog = window->findChild<QMessageBox*>("errorDialog");
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->text().contains(QString::fromStdString(bad.string()))) << dialog->text().toStdString();
  EXPECT_TRUE(dialog->text().contains("feature_set")) << dialog->text().toStdString();
  dialog->close();
  EXPECT_EQ(window->session()->model(), before);
  EXPECT_EQ(window->models()->chosenFile(), QString::fromStdString(sim.modelFile.string()));

  // Not a model at all.
  std::ofstream(bad) << "{ not json";
  EXPECT_FALSE(window->loadModel(QString::fromStdString(bad.string())));
  EXPECT_TRUE(window->lastError().contains(QString::fromStdString(bad.string())));
  EXPECT_EQ(window->session()->model(), before);
  if (auto* again = window->findChild<QMessageBox*>("errorDialog")) again->close();
  std::filesystem::remove(bad);
}

TEST_F(IntentionTimelineTest, TrainsOnTheOpenStudyOffTheGuiThreadAndScoresWithTheResult) {
  auto window = OpenWindow();
  intent::TrainingOptions quick;
  quick.fit.n_iter = 3;
  window->models()->trainer()->setOptions(quick);
  QSignalSpy finished(window->models()->trainer(), &ModelTrainer::finished);
  window->findChild<QAction*>("trainModelAction")->trigger();
  EXPECT_TRUE(window->models()->trainer()->isBusy());
  EXPECT_NE(window->findChild<QProgressDialog*>("trainProgress"), nullptr);
  EXPECT_TRUE(window->findChild<QAction*>("cancelTrainingAction")->isEnabled());
  ASSERT_TRUE(finished.wait(60000)) << window->lastError().toStdString();

  const QString file = finished.front().at(0).toString();
  EXPECT_TRUE(file.startsWith(QString::fromStdString(m_models.string()))) << file.toStdString();
  EXPECT_NO_THROW((void)intent::LoadIntentionModel(file.toStdString()));  // saved, complete
  EXPECT_EQ(window->session()->modelSource(), file);
  EXPECT_EQ(window->models()->chosenFile(), file);  // remembered as the researcher's choice
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  EXPECT_NE(window->session()->scores(), nullptr);
  EXPECT_FALSE(window->session()->likelihoods()->isEmpty());

  // Where the model went: the status bar (also once the trial is rescored)
  // and Model → Model Info… name the file.
  QApplication::processEvents();
  EXPECT_TRUE(window->statusBar()->currentMessage().contains(file))
      << window->statusBar()->currentMessage().toStdString();
  window->findChild<QAction*>("modelInfoAction")->trigger();
  auto* info = window->findChild<QMessageBox*>("modelInfoDialog");
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(info->text().contains(file)) << info->text().toStdString();
  EXPECT_TRUE(info->text().contains("trained here")) << info->text().toStdString();
  info->close();
}

TEST_F(IntentionTimelineTest, CancellingATrainingLeavesNoModelAndSaysSo) {
  auto window = OpenWindow();
  ASSERT_TRUE(testing::WaitForAnalysis(*window->session()));
  window->findChild<QAction*>("trainModelAction")->trigger();
  ASSERT_TRUE(window->models()->trainer()->isBusy());
  window->findChild<QAction*>("cancelTrainingAction")->trigger();
  EXPECT_FALSE(window->models()->trainer()->isBusy());
  EXPECT_EQ(window->session()->model(), nullptr);
  EXPECT_TRUE(window->session()->likelihoods()->status().contains("cancelled"))
      << window->session()->likelihoods()->status().toStdString();
  QTest::qWait(50);
  EXPECT_EQ(window->findChild<QProgressDialog*>("trainProgress"), nullptr);
}

}  // namespace
}  // namespace intentscope::widgets
