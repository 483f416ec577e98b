// End-to-end: simulate a small 5-participant study, then train, predict and
// evaluate with intentscope-cli as a researcher would.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/common/sha256.h"
#include "tests/support/run_command.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

class CliIntentTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("intentscope-cli-intent-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const auto r = RunCommand(kCli + " simulate --out " + Study() + " --participants 5 --trials-per-block 3 --seed 5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string Study() { return (dir_ / "study").string(); }
  static std::filesystem::path dir_;
};

std::filesystem::path CliIntentTest::dir_;

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(CliIntentTest, TrainWritesAModelWithProvenanceAndPredictScoresEveryFrame) {
  const auto model = dir_ / "model.json";
  auto r = RunCommand(kCli + " train " + Study() + " --features aoi+gs --window 0.3 --out " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = nlohmann::json::parse(Slurp(model));
  EXPECT_EQ(m["feature_set"], "aoi+gs");
  EXPECT_DOUBLE_EQ(m["window_s"].get<double>(), 0.3);
  EXPECT_EQ(m["pick"]["n_features"], 5);
  EXPECT_EQ(m["provenance"]["participants"].size(), 5u);
  // The study's own labels.csv, by its digest (issue 19).
  EXPECT_EQ(m["provenance"]["labels"]["version"], "");
  EXPECT_EQ(m["provenance"]["labels"]["file"], "labels.csv");
  EXPECT_EQ(m["provenance"]["labels"]["sha256"], Sha256OfFile(std::filesystem::path(Study()) / "labels.csv"));

  const auto pred = dir_ / "pred.csv";
  r = RunCommand(kCli + " predict " + Study() + " --model " + model.string() + " --out " + pred.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(pred);
  std::string header;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("trial,time,hand,score_a0"));
  EXPECT_THAT(header, HasSubstr("score_other_hand,prediction,phase,bimanual"));
  EXPECT_THAT(header, ::testing::EndsWith(",window_full"));
  int rows = 0, predicted = 0, partial = 0;
  std::string first_trial;
  for (std::string line; std::getline(in, line); ++rows) {
    if (line.find(",pick,") != std::string::npos || line.find(",place,") != std::string::npos) ++predicted;
    const std::string trial = line.substr(0, line.find(','));
    if (first_trial.empty()) first_trial = trial;
    // The 0.3 s window is 36 frames at 120 Hz: the first 35 of each trial, two rows each, are partial.
    if (trial == first_trial) partial += line.back() == '0';
  }
  EXPECT_GT(rows, 1000);
  EXPECT_GT(predicted, 0);
  EXPECT_EQ(partial, 2 * 35);
}

TEST_F(CliIntentTest, AModelKeepsItsAoiShapesAndPredictComputesThemAlike) {
  const auto model = dir_ / "model-exact.json";
  auto r = RunCommand(kCli + " train " + Study() + " --features aoi+gs --aoi-shapes exact --out " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json m = nlohmann::json::parse(Slurp(model));
  EXPECT_EQ(m["aoi_shapes"], "exact");
  EXPECT_EQ(m["schema_version"], 4);
  const auto exact_pred = dir_ / "pred-exact.csv", boxes_pred = dir_ / "pred-boxes.csv";
  r = RunCommand(kCli + " predict " + Study() + " --model " + model.string() + " --out " + exact_pred.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The same HMMs told their features were boxes score other features.
  m["aoi_shapes"] = "boxes";
  const auto relabeled = dir_ / "model-relabeled.json";
  std::ofstream(relabeled) << m.dump();
  r = RunCommand(kCli + " predict " + Study() + " --model " + relabeled.string() + " --out " + boxes_pred.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string exact = Slurp(exact_pred), boxes = Slurp(boxes_pred);
  EXPECT_EQ(std::count(exact.begin(), exact.end(), '\n'), std::count(boxes.begin(), boxes.end(), '\n'));
  EXPECT_NE(exact, boxes);
}

// A label version: the model learns from it (fewer segments than labels.csv)
// and records its name, file and SHA-256.
TEST_F(CliIntentTest, TrainOnALabelVersionRecordsItInTheProvenance) {
  const std::filesystem::path study = Study();
  std::ifstream in(study / "labels.csv");
  std::string header, row, kept;
  std::getline(in, header);
  int rows = 0, picks = 0, all_picks = 0;
  for (; std::getline(in, row); ++rows) {
    const bool pick = row.find(",pick,") != std::string::npos;
    all_picks += pick;
    if (rows / 2 % 2 == 0) {  // every other trial (two segments each: pick, place)
      kept += row + "\n";
      picks += pick;
    }
  }
  std::filesystem::create_directories(study / "labels");
  const auto version = study / "labels" / "half.csv";
  std::ofstream(version) << header << "\n" << kept;

  const auto model = dir_ / "model-half.json";
  auto r = RunCommand(kCli + " train " + Study() +
                      " --labels-version half --features aoi+gs --scoring likelihood --out " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string sha = Sha256OfFile(version);
  EXPECT_THAT(r.output, HasSubstr("labels: labels/half.csv, version half (sha256 " + sha.substr(0, 12) + ")"));
  const nlohmann::json m = nlohmann::json::parse(Slurp(model));
  EXPECT_EQ(m["provenance"]["labels"]["version"], "half");
  EXPECT_EQ(m["provenance"]["labels"]["file"], "labels/half.csv");
  EXPECT_EQ(m["provenance"]["labels"]["sha256"], sha);
  EXPECT_EQ(m["provenance"]["pick"]["sequences"], picks) << "trained on the version's segments";
  EXPECT_LT(picks, all_picks);

  // The same file by path is recognized as the version; the two options exclude each other.
  r = RunCommand(kCli + " train " + Study() + " --labels " + version.string() +
                 " --features aoi+gs --scoring likelihood --out " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(Slurp(model))["provenance"]["labels"]["version"], "half");
  r = RunCommand(kCli + " train " + Study() + " --labels " + version.string() + " --labels-version half --out " +
                 model.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("excludes"));
  r = RunCommand(kCli + " train " + Study() + " --labels-version nope --out " + model.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output,
              HasSubstr((study / "labels" / "nope.csv").string() + ": no label version 'nope' (versions: half)"));
  std::filesystem::remove_all(study / "labels");
}

TEST_F(CliIntentTest, EvaluateWritesTheReportAndFigures) {
  const auto out = dir_ / "report";
  const auto r = RunCommand(kCli + " evaluate " + Study() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("[100%]")) << "no progress line";
  // Into a pipe (not a terminal) progress comes as whole lines, one per
  // stage: a line rewritten with \r is never seen in a log (issue 18).
  EXPECT_EQ(r.output.find('\r'), std::string::npos);
  EXPECT_GE(std::count(r.output.begin(), r.output.end(), '\n'), 30) << r.output;
  EXPECT_THAT(r.output, HasSubstr("] aoi+tpa / hands: training 2 folds\n"));
  const nlohmann::json report = nlohmann::json::parse(Slurp(out / "report.json"));
  ASSERT_EQ(report["ablation"].size(), 8u);
  for (const auto& row : report["ablation"]) {
    EXPECT_THAT((std::vector<std::string>{"all", "aoi+gs", "tpa+gs", "aoi+tpa"}),
                ::testing::Contains(row["features"].get<std::string>()));
    EXPECT_THAT((std::vector<std::string>{"users", "hands"}),
                ::testing::Contains(row["validation"].get<std::string>()));
    for (const char* key : {"f1", "predictability"}) {
      EXPECT_GE(row[key].get<double>(), 0.0);
      EXPECT_LE(row[key].get<double>(), 1.0);
    }
    EXPECT_GE(row["pick_place_confusions"].get<int>(), 0);
    // Per class, folds pooled: the macro figures are their means over the
    // classes that have one (null elsewhere, never NaN).
    ASSERT_EQ(row["class_f1"].size(), report["classes"].size());
    ASSERT_EQ(row["class_predictability"].size(), report["classes"].size());
    for (const char* key : {"f1", "predictability"}) {
      double sum = 0;
      int n = 0;
      for (const auto& v : row[std::string("class_") + key])
        if (!v.is_null()) {
          EXPECT_GE(v.get<double>(), 0.0);
          EXPECT_LE(v.get<double>(), 1.0);
          sum += v.get<double>();
          ++n;
        }
      ASSERT_GT(n, 0) << key;
      EXPECT_NEAR(sum / n, row[key].get<double>(), 1e-12) << key;
    }
    EXPECT_EQ(row["confusion_counts"].size(), report["classes"].size());
  }
  // The main model's confusion matrix is the all / users row's.
  EXPECT_EQ(report["ablation"][0]["features"], "all");
  EXPECT_EQ(report["ablation"][0]["validation"], "users");
  EXPECT_EQ(report["ablation"][0]["confusion_counts"], report["confusion"]["counts"]);
  EXPECT_EQ(report["aoi_shapes"], "boxes");
  EXPECT_TRUE(report["baseline"].contains("f1"));
  EXPECT_TRUE(report["baseline"].contains("predictability"));
  // Both rules in one run: each with the full ablation and a baseline
  // comparison at matched predictability; the default rule's are today's keys.
  ASSERT_TRUE(report.contains("rules"));
  for (const char* rule : {"likelihood", "likelihood-ratio"}) {
    const nlohmann::json& results = report["rules"][rule];
    ASSERT_EQ(results["ablation"].size(), 8u) << rule;
    for (std::size_t i = 0; i < 8; ++i)
      for (const auto& [key, value] : report["ablation"][i].items())
        EXPECT_TRUE(results["ablation"][i].contains(key)) << key;
    EXPECT_EQ(results["baseline"]["f1"], report["baseline"]["f1"]) << "the fixation baseline has no rule";
    const nlohmann::json& m = results["baseline"]["matched"];
    for (const char* key : {"threshold", "f1", "predictability", "reached"}) EXPECT_TRUE(m.contains(key)) << key;
    if (m["reached"].get<bool>()) {
      EXPECT_LE(m["predictability"].get<double>(), results["baseline"]["predictability"].get<double>() + 1e-12);
    }
  }
  EXPECT_EQ(report["rules"]["likelihood-ratio"]["ablation"], report["ablation"]);
  EXPECT_EQ(report["rules"]["likelihood-ratio"]["baseline"], report["baseline"]);
  EXPECT_NE(report["rules"]["likelihood"]["ablation"], report["ablation"]);
  int plain_findings = 0, ratio_findings = 0;
  for (const auto& f : report["findings"]) {
    plain_findings += f["rule"] == "likelihood";
    ratio_findings += f["rule"] == "likelihood-ratio";
  }
  EXPECT_EQ(plain_findings, 8) << "four findings, for users and for hands";
  EXPECT_EQ(ratio_findings, 3);
  EXPECT_EQ(report["window_sweep"].size(), 8u);
  EXPECT_EQ(report["earliness"]["pick"].size(), 10u);
  for (const char* f : {"report.md", "confusion_matrix.svg", "window_size.svg", "earliness_pick.svg",
                        "earliness_place.svg", "per_class_f1.svg", "ablation_f1.svg"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_THAT(Slurp(out / "report.md"), HasSubstr("| aoi+tpa | hands |"));
  EXPECT_THAT(Slurp(out / "report.md"), HasSubstr("## Per class (folds pooled)"));
  EXPECT_THAT(Slurp(out / "report.md"), HasSubstr("| F1 likelihood | F1 ratio | F1 (paper) |"));
  // Every figure also as a one-page PDF of the figure's own size (SPEC §11:
  // PNG, SVG, PDF), for pdflatex — by a CLI built with Qt (not the sanitizer build's).
  for (const char* f : {"confusion_matrix", "ablation_f1", "earliness_pick"}) {
    if (!INTENTSCOPE_CLI_FIGURES) break;
    const std::string pdf = Slurp(out / (std::string(f) + ".pdf"));
    ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u) << f;
    const std::string svg = Slurp(out / (std::string(f) + ".svg"));
    const std::size_t vb = svg.find("viewBox=\"0 0 ");
    ASSERT_NE(vb, std::string::npos) << f;
    const double width_pt = std::stod(svg.substr(vb + 13));
    const std::size_t box = pdf.find("/MediaBox [0 0 ");
    ASSERT_NE(box, std::string::npos) << f;
    EXPECT_NEAR(std::stod(pdf.substr(box + 15)), width_pt, 1.0) << f;
  }

  // Asking for the paper's rule changes what leads, not what is computed:
  // the same models, the same two rules.
  const auto plain_out = dir_ / "report-likelihood";
  const auto p =
      RunCommand(kCli + " evaluate " + Study() + " --scoring likelihood --no-png --out " + plain_out.string());
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const nlohmann::json plain = nlohmann::json::parse(Slurp(plain_out / "report.json"));
  EXPECT_EQ(plain["scoring"], "likelihood");
  EXPECT_EQ(plain["rules"], report["rules"]);
  EXPECT_EQ(plain["ablation"], report["rules"]["likelihood"]["ablation"]);
}

TEST_F(CliIntentTest, BadInputFailsWithTheFieldOrFileNamed) {
  auto r =
      RunCommand(kCli + " predict " + Study() + " --model /nonexistent/model.json --out " + (dir_ / "x.csv").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/model.json"));
  r = RunCommand(kCli + " train " + Study() + " --features gaze --out " + (dir_ / "m.json").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("--features"));
  r = RunCommand(kCli + " train " + Study() + " --participants P99 --out " + (dir_ / "m.json").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("P99"));
}

}  // namespace
}  // namespace intentscope
