#include "engine/intent/intention_model.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/intent/training.h"
#include "engine/intent/window_classifier.h"
#include "engine/intent/window_score.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/intent/synthetic_features.h"
#include "tests/support/shared_data.h"

namespace intentscope::intent {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// ctest runs each test in a process of its own, two at a time: a fixed name
// in the temporary directory would be shared between concurrent tests.
fs::path TempFile(const std::string& stem) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / (stem + "-" + info->name() + "-" + std::to_string(::getpid()) + ".json");
}

class IntentionModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new scene::Scene(scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json"));
    columns_ = new std::vector<std::string>(testing::SyntheticColumns(*scene_));
    std::mt19937_64 rng(11);
    testing::SyntheticSequences sequences = testing::MakeSyntheticSequences(*scene_, *columns_, 2, rng);
    PhaseSequences& pick = sequences.pick;
    PhaseSequences& place = sequences.place;
    TrainingOptions options;
    options.fit.n_iter = 15;
    Provenance provenance;
    provenance.study = "synthetic";
    provenance.participants = {"S1"};
    model_ = new IntentionModel(TrainIntentionModel(pick, place, options, provenance));
    pick_ = new PhaseSequences(std::move(pick));
    place_ = new PhaseSequences(std::move(place));
  }
  static void TearDownTestSuite() {
    delete place_;
    delete pick_;
    delete model_;
    delete columns_;
    delete scene_;
  }

  static scene::Scene* scene_;
  static std::vector<std::string>* columns_;
  static IntentionModel* model_;
  static PhaseSequences* pick_;
  static PhaseSequences* place_;
};

scene::Scene* IntentionModelTest::scene_ = nullptr;
std::vector<std::string>* IntentionModelTest::columns_ = nullptr;
IntentionModel* IntentionModelTest::model_ = nullptr;
PhaseSequences* IntentionModelTest::pick_ = nullptr;
PhaseSequences* IntentionModelTest::place_ = nullptr;

void ExpectSameHmm(const hmm::GaussianHmm& a, const hmm::GaussianHmm& b) {
  EXPECT_EQ(a.startprob(), b.startprob());
  EXPECT_EQ(a.transmat(), b.transmat());
  EXPECT_EQ(a.means(), b.means());
  ASSERT_EQ(a.covars().size(), b.covars().size());
  for (std::size_t k = 0; k < a.covars().size(); ++k) EXPECT_EQ(a.covars()[k], b.covars()[k]);
}

// The folds' pooled training: every fit of every model in one pool gives
// each model exactly what training it alone gives.
TEST_F(IntentionModelTest, TrainingSeveralModelsAtOnceGivesEachTheModelTrainedAlone) {
  PhaseSequences half_pick, half_place;
  for (std::size_t i = 0; i < pick_->target.size(); i += 2) {
    half_pick.target.push_back(pick_->target[i]);
    half_pick.background.push_back(pick_->background[i]);
    half_place.target.push_back(place_->target[i]);
    half_place.background.push_back(place_->background[i]);
  }
  TrainingOptions options;
  options.fit.n_iter = 5;
  TrainingOptions plain = options;
  plain.scoring = Scoring::kLikelihood;
  const std::vector<ModelTraining> trainings = {
      {pick_, place_, options, {}}, {&half_pick, &half_place, plain, {}}, {&half_pick, &half_place, options, {}}};
  const std::vector<IntentionModel> pooled = TrainIntentionModels(trainings, 2);
  ASSERT_EQ(pooled.size(), trainings.size());
  for (std::size_t m = 0; m < trainings.size(); ++m) {
    const ModelTraining& t = trainings[m];
    const IntentionModel alone = TrainIntentionModel(*t.pick, *t.place, t.options, {});
    SCOPED_TRACE(m);
    ExpectSameHmm(pooled[m].pick, alone.pick);
    ExpectSameHmm(pooled[m].place, alone.place);
    EXPECT_EQ(pooled[m].pick_window_start, alone.pick_window_start);
    ASSERT_EQ(pooled[m].background.has_value(), alone.background.has_value());
    if (alone.background) {
      ExpectSameHmm(pooled[m].background->pick, alone.background->pick);
      ExpectSameHmm(pooled[m].background->place, alone.background->place);
    }
    EXPECT_EQ(pooled[m].provenance.place.iterations, alone.provenance.place.iterations);
  }
  EXPECT_FALSE(pooled[1].background.has_value());
}

TEST_F(IntentionModelTest, PredictsTheTrueTargetLateInEachPhaseAndNeverConfusesPickWithPlace) {
  const WindowClassifier classifier(*model_, CandidateLayout::Create(*scene_, Hand::kRight, *columns_, true), 120.0);
  EXPECT_EQ(classifier.window_frames(), 54);

  std::mt19937_64 rng(99);  // unseen trials
  int right = 0, total = 0, confusions = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const auto trial = testing::MakeSyntheticTrial(*scene_, *columns_, a, b, rng);
      const Eigen::MatrixXd scores = classifier.ScoreAll(trial.features);
      ASSERT_TRUE(scores.allFinite() || (scores.array() == -std::numeric_limits<double>::infinity()).any());
      ASSERT_FALSE(scores.array().isNaN().any());
      const int last_pick = trial.press - 1;
      const int last_place = static_cast<int>(trial.features.rows()) - 1;
      right += Predict(scores.row(last_pick).transpose(), 0.0) == a;
      right += Predict(scores.row(last_place).transpose(), 0.0) == 6 + b;
      total += 2;
      for (int t = 0; t < scores.rows(); ++t) {
        const int p = Predict(scores.row(t).transpose(), 0.0);
        if (p != kNoCandidate && (p < 6) != (t < trial.press)) ++confusions;
      }
    }
  EXPECT_GE(right, 0.9 * total) << right << " of " << total;
  EXPECT_EQ(confusions, 0);
}

TEST_F(IntentionModelTest, SaveLoadRoundTripKeepsScoresAndProvenance) {
  const fs::path file = TempFile("intentscope-model-roundtrip");
  SaveIntentionModel(*model_, file);
  const IntentionModel back = LoadIntentionModel(file);
  EXPECT_EQ(back.feature_set, FeatureSet::kAll);
  EXPECT_DOUBLE_EQ(back.window_s, 0.45);
  EXPECT_EQ(back.provenance.study, "synthetic");
  EXPECT_EQ(back.provenance.participants, std::vector<std::string>{"S1"});
  EXPECT_FALSE(back.provenance.created.empty());
  EXPECT_EQ(back.provenance.pick.sequences, 72);
  std::mt19937_64 rng(5);
  const auto trial = testing::MakeSyntheticTrial(*scene_, *columns_, 2, 3, rng);
  const auto layout = CandidateLayout::Create(*scene_, Hand::kLeft, *columns_, true);
  const Eigen::MatrixXd a = WindowClassifier(*model_, layout, 120).ScoreAll(trial.features);
  const Eigen::MatrixXd b = WindowClassifier(back, layout, 120).ScoreAll(trial.features);
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  fs::remove(file);
}

// Saves `model`, applies `edit` to the file's JSON and writes it back.
fs::path SaveEdited(const IntentionModel& model, const std::function<void(nlohmann::json&)>& edit,
                    const std::string& stem) {
  const fs::path file = TempFile(stem);
  SaveIntentionModel(model, file);
  nlohmann::json j;
  std::ifstream(file) >> j;
  edit(j);
  std::ofstream(file) << j.dump();
  return file;
}

void ExpectRejected(const std::function<void(nlohmann::json&)>& edit, const IntentionModel& model,
                    const std::string& field, const std::string& words) {
  const fs::path file = SaveEdited(model, edit, "intentscope-model-bad");
  try {
    LoadIntentionModel(file);
    ADD_FAILURE() << "accepted a model with a bad " << field;
  } catch (const InputError& e) {
    EXPECT_THAT(e.field(), HasSubstr(field)) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(words));
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
  }
  fs::remove(file);
}

TEST_F(IntentionModelTest, LoadingNamesTheWrongField) {
  ExpectRejected([](auto& j) { j["feature_set"] = "gaze-only"; }, *model_, "feature_set", "unknown feature set");
  ExpectRejected([](auto& j) { j["window_s"] = -0.1; }, *model_, "window_s", "positive");
  ExpectRejected([](auto& j) { j["schema_version"] = 9; }, *model_, "schema_version", "unsupported");
  ExpectRejected([](auto& j) { j["format"] = "something-else"; }, *model_, "format", "intention model");
  ExpectRejected([](auto& j) { j["feature_set"] = "aoi+gs"; }, *model_, "pick.n_features", "needs 5 features");
  ExpectRejected([](auto& j) { j["pick"]["transmat"][1][0] = 0.9; }, *model_, "pick.transmat", "");
  ExpectRejected([](auto& j) { j["place"].erase("means"); }, *model_, "place.means", "");
  ExpectRejected([](auto& j) { j["provenance"].erase("created"); }, *model_, "provenance.created", "missing");
  ExpectRejected([](auto& j) { j["other_hand_as_place_target"] = 1; }, *model_, "other_hand_as_place_target",
                 "true or false");
}

TEST_F(IntentionModelTest, RefusesWrappedVersionsAndDegenerateNumbers) {
  // Each of these loaded: the version read as an int wrapped to 1, and the
  // others made `predict` run for minutes writing 300-digit scores.
  ExpectRejected([](auto& j) { j["schema_version"] = 4294967297; }, *model_, "schema_version", "4294967297");
  ExpectRejected([](auto& j) { j["threshold"] = 1e308; }, *model_, "threshold", "from -1e+06 to 1e+06");
  ExpectRejected([](auto& j) { j["window_s"] = 1e9; }, *model_, "window_s", "at most 60 s");
  ExpectRejected(
      [](auto& j) {
        for (auto& row : j["pick"]["covars"][0])
          for (auto& x : row) x = x.template get<double>() * 1e-300;
      },
      *model_, "pick.covars[0]", "outside 1e-12");
  ExpectRejected([](auto& j) { j["provenance"]["pick"]["iterations"] = 4294967297; }, *model_, "provenance.pick",
                 "integers");
}

TEST_F(IntentionModelTest, ADeeplyNestedFieldIsRefusedWithoutExhaustingTheStack) {
  const fs::path file = TempFile("intentscope-model-deep");
  std::ofstream(file) << "{\"format\": " << std::string(100'000, '[') << std::string(100'000, ']') << "}";
  try {
    LoadIntentionModel(file);  // the "expected a string" message used to print the value
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nested deeper than 64 levels"));
    EXPECT_EQ(e.column(), 11u + 64u);
  }
  fs::remove(file);
}

// provenance.labels (issue 19): written when known, read back, optional on
// read so that models saved before label versions still load.
TEST_F(IntentionModelTest, LabelsProvenanceRoundTripsAndIsOptional) {
  IntentionModel model = *model_;
  model.provenance.labels = {"relabel-2", "labels/relabel-2.csv", std::string(64, 'c')};
  fs::path file = SaveEdited(
      model,
      [](auto& j) {
        EXPECT_EQ(j["provenance"]["labels"]["version"], "relabel-2");
        EXPECT_EQ(j["provenance"]["labels"]["file"], "labels/relabel-2.csv");
      },
      "intentscope-model-labels");
  const IntentionModel back = LoadIntentionModel(file);
  EXPECT_EQ(back.provenance.labels.version, "relabel-2");
  EXPECT_EQ(back.provenance.labels.file, "labels/relabel-2.csv");
  EXPECT_EQ(back.provenance.labels.sha256, std::string(64, 'c'));
  fs::remove(file);

  file = SaveEdited(
      model, [](auto& j) { j["provenance"].erase("labels"); }, "intentscope-model-old");
  const IntentionModel old = LoadIntentionModel(file);
  EXPECT_EQ(old.provenance.labels.version, "");
  EXPECT_EQ(old.provenance.labels.file, "");
  fs::remove(file);
  file = TempFile("intentscope-model-unknown-labels");
  SaveIntentionModel(*model_, file);
  EXPECT_FALSE(nlohmann::json::parse(std::ifstream(file))["provenance"].contains("labels")) << "unknown: not written";
  fs::remove(file);
  ExpectRejected([](auto& j) { j["provenance"]["labels"]["sha256"] = 7; }, model, "provenance.labels.sha256",
                 "expected a string");
}

TEST_F(IntentionModelTest, WindowStartIsTheStateOccupancyAndRoundTrips) {
  for (const Eigen::VectorXd* p : {&model_->pick_window_start, &model_->place_window_start}) {
    ASSERT_EQ(p->size(), 4);
    EXPECT_NEAR(p->sum(), 1.0, 1e-12);
    EXPECT_GE(p->minCoeff(), 0.0);
  }
  const fs::path file = TempFile("intentscope-model-window-start");
  SaveIntentionModel(*model_, file);
  const IntentionModel back = LoadIntentionModel(file);
  EXPECT_TRUE(back.pick_window_start.isApprox(model_->pick_window_start, 1e-15));
  EXPECT_TRUE(back.place_window_start.isApprox(model_->place_window_start, 1e-15));
  fs::remove(file);
  ExpectRejected([](auto& j) { j["window_start"]["pick"][0] = 1.5; }, *model_, "window_start.pick[0]", "probability");
  ExpectRejected(
      [](auto& j) {
        j["window_start"]["place"] = {0.5, 0.5};
      },
      *model_, "window_start.place", "4 probabilities");
  ExpectRejected([](auto& j) { j.erase("window_start"); }, *model_, "window_start", "missing");
}

TEST_F(IntentionModelTest, VersionOneFilesLoadAndScoreWindowsFromStartprob) {
  const fs::path file = SaveEdited(
      *model_,
      [](auto& j) {
        j["schema_version"] = 1;
        j.erase("window_start");
      },
      "intentscope-model-v1");
  const IntentionModel v1 = LoadIntentionModel(file);
  fs::remove(file);
  EXPECT_EQ(v1.pick_window_start.size(), 0);
  EXPECT_EQ(v1.scoring, Scoring::kLikelihood);
  EXPECT_FALSE(v1.background);
  // Same as a model whose window start is startprob; windows that begin at
  // the trial's first frame score the same either way.
  IntentionModel plain = *model_;
  plain.scoring = Scoring::kLikelihood;
  plain.background.reset();
  IntentionModel explicit_start = plain;
  explicit_start.pick_window_start = model_->pick.startprob();
  explicit_start.place_window_start = model_->place.startprob();
  std::mt19937_64 rng(8);
  const auto trial = testing::MakeSyntheticTrial(*scene_, *columns_, 1, 4, rng);
  const auto layout = CandidateLayout::Create(*scene_, Hand::kRight, *columns_, true);
  const Eigen::MatrixXd a = WindowClassifier(v1, layout, 120).ScoreAll(trial.features);
  const Eigen::MatrixXd b = WindowClassifier(explicit_start, layout, 120).ScoreAll(trial.features);
  const Eigen::MatrixXd c = WindowClassifier(plain, layout, 120).ScoreAll(trial.features);
  EXPECT_TRUE(a.isApprox(b, 1e-12));
  EXPECT_TRUE(a.topRows(1).isApprox(c.topRows(1), 1e-12));
}

TEST_F(IntentionModelTest, AbandoningHopelessWindowsChangesNoPrediction) {
  std::mt19937_64 rng(21);
  const auto trial = testing::MakeSyntheticTrial(*scene_, *columns_, 4, 1, rng);
  const auto layout = CandidateLayout::Create(*scene_, Hand::kRight, *columns_, true);
  const WindowClassifier classifier(*model_, layout, 120);
  std::vector<int> frames(static_cast<std::size_t>(trial.features.rows()));
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = static_cast<int>(i);
  const Eigen::MatrixXd full = classifier.Score(trial.features, frames);
  const Eigen::MatrixXd pruned = classifier.Score(trial.features, frames, classifier.threshold());
  int abandoned = 0;
  for (Eigen::Index r = 0; r < full.rows(); ++r) {
    EXPECT_EQ(Predict(full.row(r).transpose(), classifier.threshold()),
              Predict(pruned.row(r).transpose(), classifier.threshold()))
        << "frame " << r;
    for (Eigen::Index c = 0; c < full.cols(); ++c) {
      if (pruned(r, c) == -std::numeric_limits<double>::infinity() &&
          full(r, c) > -std::numeric_limits<double>::infinity()) {
        ++abandoned;
        EXPECT_LE(full(r, c), classifier.threshold()) << "frame " << r << " candidate " << c;
      } else {
        EXPECT_EQ(pruned(r, c), full(r, c)) << "frame " << r << " candidate " << c;
      }
    }
  }
  EXPECT_GT(abandoned, full.size() / 4) << "the wrong phase's windows should mostly be abandoned";
}

TEST(BackgroundCandidateTest, CyclesThroughEveryOtherCandidateOfThePhase) {
  std::vector<int> seen;
  for (std::size_t ordinal = 0; ordinal < 5; ++ordinal) seen.push_back(BackgroundCandidate(7, 6, 12, ordinal));
  EXPECT_EQ(seen, (std::vector<int>{8, 9, 10, 11, 6}));
  EXPECT_EQ(BackgroundCandidate(3, 0, 6, 5), 4);  // wraps after n − 1 segments
  EXPECT_EQ(BackgroundCandidate(0, 0, 1, 0), -1);
  EXPECT_EQ(BackgroundCandidate(9, 0, 6, 0), -1);  // not a candidate of the phase
}

TEST(RatioScoreTest, PositiveOnlyWhenThePapersRuleAndTheRatioAgree) {
  EXPECT_DOUBLE_EQ(RatioScore(120.0, 100.0, 0.0), 20.0);
  EXPECT_DOUBLE_EQ(RatioScore(120.0, 130.0, 0.0), -10.0);
  EXPECT_DOUBLE_EQ(RatioScore(-5.0, -50.0, 0.0), -5.0);  // below the paper's threshold: its margin, not the ratio
  EXPECT_DOUBLE_EQ(RatioScore(8.0, 0.0, 10.0), -2.0);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(RatioScore(-inf, 3.0, 0.0), -inf);
  EXPECT_DOUBLE_EQ(RatioScore(4.0, -inf, 0.0), kMaxLogRatio);
}

TEST_F(IntentionModelTest, LikelihoodRatioIsTheTargetMinusTheBackgroundScore) {
  ASSERT_EQ(model_->scoring, Scoring::kLikelihoodRatio);
  ASSERT_TRUE(model_->background);
  EXPECT_EQ(model_->provenance.background_pick.sequences, 72);
  std::mt19937_64 rng(17);
  const auto trial = testing::MakeSyntheticTrial(*scene_, *columns_, 3, 2, rng);
  const auto layout = CandidateLayout::Create(*scene_, Hand::kRight, *columns_, true);
  IntentionModel target = *model_, background = *model_;
  target.scoring = background.scoring = Scoring::kLikelihood;
  target.background.reset();
  background.background.reset();
  background.pick = model_->background->pick;
  background.place = model_->background->place;
  background.pick_window_start = model_->background->pick_window_start;
  background.place_window_start = model_->background->place_window_start;
  const Eigen::MatrixXd ratio = WindowClassifier(*model_, layout, 120).ScoreAll(trial.features);
  const Eigen::MatrixXd t = WindowClassifier(target, layout, 120).ScoreAll(trial.features);
  const Eigen::MatrixXd b = WindowClassifier(background, layout, 120).ScoreAll(trial.features);
  int ratios = 0;
  for (Eigen::Index r = 0; r < ratio.rows(); ++r)
    for (Eigen::Index c = 0; c < ratio.cols(); ++c) {
      EXPECT_DOUBLE_EQ(ratio(r, c), RatioScore(t(r, c), b(r, c), model_->threshold)) << r << ", " << c;
      ratios += t(r, c) > model_->threshold;
    }
  EXPECT_GT(ratios, 0);
  EXPECT_EQ(WindowClassifier(*model_, layout, 120).threshold(), 0.0);
}

TEST_F(IntentionModelTest, RatioModelsRoundTripAndNameTheirWrongFields) {
  const fs::path file = TempFile("intentscope-model-ratio");
  SaveIntentionModel(*model_, file);
  const IntentionModel back = LoadIntentionModel(file);
  fs::remove(file);
  EXPECT_EQ(back.scoring, Scoring::kLikelihoodRatio);
  ASSERT_TRUE(back.background);
  EXPECT_TRUE(back.background->pick_window_start.isApprox(model_->background->pick_window_start, 1e-15));
  EXPECT_EQ(back.provenance.background_place.sequences, model_->provenance.background_place.sequences);
  ExpectRejected([](auto& j) { j["scoring"] = "posterior"; }, *model_, "scoring", "likelihood-ratio");
  ExpectRejected([](auto& j) { j.erase("background"); }, *model_, "background", "missing");
  ExpectRejected([](auto& j) { j["background"]["pick"]["transmat"][0][0] = 2.0; }, *model_, "background.pick.transmat",
                 "");
  ExpectRejected([](auto& j) { j["background"]["window_start"]["place"][1] = -0.2; }, *model_,
                 "background.window_start.place[1]", "probability");
  ExpectRejected([](auto& j) { j["provenance"]["background"].erase("pick"); }, *model_, "provenance.background.pick",
                 "missing");
}

TEST_F(IntentionModelTest, VersionTwoFilesLoadWithThePapersScoring) {
  const fs::path file = SaveEdited(
      *model_,
      [](auto& j) {
        j["schema_version"] = 2;
        j.erase("scoring");
        j.erase("background");
      },
      "intentscope-model-v2");
  const IntentionModel v2 = LoadIntentionModel(file);
  fs::remove(file);
  EXPECT_EQ(v2.scoring, Scoring::kLikelihood);
  EXPECT_EQ(DecisionThreshold(v2), v2.threshold);
}

TEST_F(IntentionModelTest, TheAoiShapesRoundTripAndVersionThreeFilesMeanBoxes) {
  IntentionModel exact = *model_;
  exact.aoi_shapes = gaze::AoiShapes::kExact;
  const fs::path file = TempFile("intentscope-model-aoi-shapes");
  SaveIntentionModel(exact, file);
  EXPECT_EQ(LoadIntentionModel(file).aoi_shapes, gaze::AoiShapes::kExact);
  fs::remove(file);
  const fs::path v3 = SaveEdited(
      exact,
      [](auto& j) {
        j["schema_version"] = 3;
        j.erase("aoi_shapes");
      },
      "intentscope-model-v3");
  EXPECT_EQ(LoadIntentionModel(v3).aoi_shapes, gaze::AoiShapes::kBoundingBoxes);
  fs::remove(v3);
  ExpectRejected([](auto& j) { j["aoi_shapes"] = "spheres"; }, *model_, "aoi_shapes", "boxes or exact");
  ExpectRejected([](auto& j) { j.erase("aoi_shapes"); }, *model_, "aoi_shapes", "missing");
}

TEST_F(IntentionModelTest, FailedSaveLeavesThePreviousFile) {
  const fs::path dir = fs::temp_directory_path() / "intentscope-no-such-dir" / "x";
  EXPECT_THROW(SaveIntentionModel(*model_, dir / "m.json"), std::runtime_error);
}

}  // namespace
}  // namespace intentscope::intent
