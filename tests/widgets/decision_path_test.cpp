// One decision path (SPEC §8, issue 17): `intentscope-cli predict`, the
// evaluation (eval::TestModel, what every fold of `evaluate` runs) and the
// desktop tool (TrialScores over the GUI's own TrialFeatures) give the same
// predictions for the same model — with a non-zero threshold, where
// `predict` once decided with the model's log-likelihood threshold instead
// of the ratio's 0 and emitted predictions the other two rejected.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/eval/dataset.h"
#include "engine/eval/model_test.h"
#include "engine/intent/candidates.h"
#include "engine/intent/intention_model.h"
#include "engine/study/study_io.h"
#include "tests/support/run_command.h"
#include "widgets/replay/trial_features.h"
#include "widgets/replay/trial_scores.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;
const std::string kCli = INTENTSCOPE_CLI;

// (trial, hand) → per-frame prediction "phase target" ("" = none), from a
// prediction CSV (docs/FORMAT.md, "Prediction CSV").
using CsvPredictions = std::map<std::pair<std::string, std::string>, std::vector<std::string>>;

CsvPredictions ReadPredictions(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t prediction = column("prediction"), phase = column("phase");
  CsvPredictions out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    cells.resize(header.size());
    out[{cells[0], cells[2]}].push_back(cells[prediction].empty() ? "" : cells[phase] + " " + cells[prediction]);
  }
  return out;
}

class DecisionPathTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("intentscope-decision-path-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const auto r = testing::RunCommand(kCli + " simulate --out " + (dir_ / "study").string() +
                                       " --participants 3 --trials-per-block 2 --seed 9");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // Trains with `train_args`, predicts with the CLI and checks the GUI's and
  // the evaluation's decisions against the CSV.
  static void ExpectOneDecisionPath(const std::string& name, const std::string& train_args) {
    const fs::path model_file = dir_ / (name + ".json"), pred = dir_ / (name + ".csv");
    const std::string study_dir = (dir_ / "study").string();
    auto r = testing::RunCommand(kCli + " train " + study_dir + " " + train_args + " --out " + model_file.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = testing::RunCommand(kCli + " predict " + study_dir + " --model " + model_file.string() + " --out " +
                            pred.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const CsvPredictions cli = ReadPredictions(pred);
    const intent::IntentionModel model = intent::LoadIntentionModel(model_file);
    ASSERT_NE(model.threshold, 0.0) << "the case is a non-zero threshold";
    const study::LoadedStudy loaded = study::LoadStudy(study_dir);
    const scene::Scene& scene = loaded.study.scene;

    // The desktop tool: its own features, its own scores.
    int predicted = 0;
    for (const auto& p : loaded.study.participants)
      for (const auto& b : p.blocks)
        for (const auto& trial : b.trials) {
          const std::optional<TrialFeatures> features =
              TrialFeatures::compute(scene, loaded.study.frame_rate, trial, nullptr, model.aoi_shapes);
          ASSERT_TRUE(features);
          const TrialScores gui = TrialScores::compute(model, scene, loaded.study.frame_rate, *features);
          for (Hand h : kBothHands) {
            const auto& expected = cli.at({trial.info.id, std::string(ToString(h))});
            const TrialScores::HandScores& hs = gui.hand(h);
            ASSERT_EQ(hs.predicted.size(), expected.size()) << trial.info.id;
            for (std::size_t t = 0; t < expected.size(); ++t) {
              const std::string shown = hs.predicted[t] < 0 ? "" : hs.candidates[hs.predicted[t]].toStdString();
              ASSERT_EQ(shown, expected[t]) << name << " " << trial.info.id << " " << ToString(h) << " frame " << t;
              predicted += !shown.empty();
            }
          }
        }
    EXPECT_GT(predicted, 100) << name << ": too few predictions to compare";

    // The evaluation: every labeled frame, counted as `evaluate` counts it.
    features::StudyFeaturesOptions fopts;
    fopts.features.with_tpa = intent::UsesTpa(model.feature_set);
    fopts.features.aoi.shapes = model.aoi_shapes;
    const auto data = eval::BuildEvaluationData(loaded.study, loaded.labels, fopts);
    ASSERT_TRUE(data);
    const eval::RuleOutcomes tested = eval::TestModel(*data, model);
    const eval::RuleOutcome& outcome = *tested[eval::RuleIndex(model.scoring)];
    eval::ConfusionMatrix from_cli(outcome.confusion.classes());
    for (const eval::SegmentFrames& s : data->segments) {
      const Hand hand = s.segment->hand;
      const auto layout = intent::CandidateLayout::Create(scene, hand, data->columns, model.other_hand_as_place_target);
      const auto truth = layout.Find(s.segment->target, s.segment->phase);
      if (!truth) continue;
      const auto& rows = cli.at({s.segment->trial, std::string(ToString(hand))});
      for (int t = s.first; t < s.end; ++t) {
        int p = eval::kNoPrediction;
        for (int c = 0; c < static_cast<int>(layout.candidates().size()); ++c) {
          const intent::Candidate& cand = layout.candidates()[static_cast<std::size_t>(c)];
          if (rows[static_cast<std::size_t>(t)] == std::string(study::ToString(cand.phase)) + " " + cand.id) p = c;
        }
        from_cli.Add(*truth, p);
      }
    }
    EXPECT_EQ(from_cli.counts(), outcome.confusion.counts()) << name;
    EXPECT_EQ(from_cli.totals(), outcome.confusion.totals()) << name;
  }

  static fs::path dir_;
};

fs::path DecisionPathTest::dir_;

TEST_F(DecisionPathTest, RatioModelWithANegativeGateDecidesAlikeEverywhere) {
  ExpectOneDecisionPath("ratio", "--threshold -40");
}

TEST_F(DecisionPathTest, LikelihoodModelWithAPositiveThresholdDecidesAlikeEverywhere) {
  ExpectOneDecisionPath("plain", "--scoring likelihood --features aoi+gs --threshold 30");
}

}  // namespace
}  // namespace intentscope::widgets
