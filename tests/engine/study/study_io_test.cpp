#include "engine/study/study_io.h"

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/scene/scene_json.h"
#include "engine/study/csv_cells.h"
#include "engine/study/json_locate.h"
#include "tests/support/shared_data.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// ---------------------------------------------------------------------------
// Fixtures: a small study of smooth random walks in the paper's scene.

scene::Scene PaperScene() {
  return scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
}

Eigen::Quaterniond RandomTurn(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  const Eigen::Vector3d axis(n(rng), n(rng), n(rng));
  const double angle = axis.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis / angle));
}

Trial MakeTrial(const std::string& id, const std::string& participant, BlockType block, int index, int frames,
                std::mt19937_64& rng) {
  Trial t;
  t.info = {id, participant, block, index, "a2", "b4", "red"};
  t.object_ids = {"a0", "a2", "a5"};
  std::normal_distribution<double> step(0.0, 0.002);
  Eigen::Vector3d eye(0.0, -0.3, 0.45), hand_l(-0.25, 0.05, 0.2), hand_r(0.25, 0.05, 0.2);
  Eigen::Vector3d dir = Eigen::Vector3d(0.0, 1.0, -0.8).normalized();
  Eigen::Quaterniond qh = Eigen::Quaterniond::Identity(), ql = qh, qr = qh;
  const Hand picker = PickingHand(block), placer = PlacingHand(block);
  for (int i = 0; i < frames; ++i) {
    t.time.push_back(i / 120.0);
    eye += Eigen::Vector3d(step(rng), step(rng), step(rng));
    dir = (dir + 5.0 * Eigen::Vector3d(step(rng), step(rng), step(rng))).normalized();
    GazeSample g;
    g.origin = eye;
    g.direction = dir;
    g.valid = !(i >= 7 && i < 10);  // a blink
    t.gaze.push_back(g);
    qh = (qh * RandomTurn(rng, 0.01)).normalized();
    t.head.push_back({eye, qh});
    hand_l += Eigen::Vector3d(step(rng), step(rng), step(rng));
    hand_r += Eigen::Vector3d(step(rng), step(rng), step(rng));
    ql = (ql * RandomTurn(rng, 0.02)).normalized();
    qr = (qr * RandomTurn(rng, 0.02)).normalized();
    HandSample l{{hand_l, ql}, false, true}, r{{hand_r, qr}, false, i != 20};
    const bool pick_down = i >= frames / 3;
    const bool place_down = i >= frames / 3 && i < frames - 5;
    (picker == Hand::kLeft ? l : r).trigger |= pick_down && (picker == placer ? place_down : i < frames / 2);
    if (picker != placer) (placer == Hand::kLeft ? l : r).trigger |= i >= frames / 2 - 3 && i < frames - 5;
    t.hands[Index(Hand::kLeft)].push_back(l);
    t.hands[Index(Hand::kRight)].push_back(r);
    for (std::size_t k = 0; k < t.object_ids.size(); ++k) {
      const Eigen::Vector3d p(-0.15 + 0.15 * static_cast<double>(k), 0.4, 0.1);
      t.object_poses.push_back(k == 1 && pick_down ? Pose{hand_r, qr} : Pose{p, Eigen::Quaterniond::Identity()});
    }
  }
  return t;
}

Study MakeStudy(int participants = 2, int trials_per_block = 2, int frames = 40) {
  std::mt19937_64 rng(20261214);
  Study s;
  s.name = "unit-study";
  s.scene = PaperScene();
  s.frame_rate = 120.0;
  for (int p = 0; p < participants; ++p) {
    Participant part;
    part.id = "P0" + std::to_string(p + 1);
    for (BlockType type : {BlockType::kRight, BlockType::kHandoverRightToLeft}) {
      Block b;
      b.type = type;
      for (int t = 0; t < trials_per_block; ++t) {
        const std::string id = part.id + "-" + std::string(ToString(type)) + "-" + std::to_string(t);
        b.trials.push_back(MakeTrial(id, part.id, type, t, frames + 3 * t, rng));
      }
      part.blocks.push_back(std::move(b));
    }
    s.participants.push_back(std::move(part));
  }
  return s;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

std::string Unlines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

std::string Join(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

// Sets the cell at 1-based (line, column) of a CSV file.
void SetCell(const fs::path& p, std::size_t line, std::size_t column, const std::string& value) {
  std::vector<std::string> lines = Lines(ReadText(p));
  std::vector<std::string> cells = Cells(lines.at(line - 1));
  cells.at(column - 1) = value;
  lines[line - 1] = Join(cells);
  WriteText(p, Unlines(lines));
}

// Removes a 1-based column from every line of a CSV file.
void RemoveColumn(const fs::path& p, std::size_t column) {
  std::vector<std::string> lines = Lines(ReadText(p));
  for (std::string& l : lines) {
    std::vector<std::string> cells = Cells(l);
    cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(column - 1));
    l = Join(cells);
  }
  WriteText(p, Unlines(lines));
}

class StudyIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("intentscope-study-io-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Saves the small study with its default labels.
  void SaveSmall() {
    study_ = MakeStudy();
    SaveStudy(study_, DefaultLabels(study_), dir_);
  }
  // Makes the saved study one written by hand (or by an older build): no
  // stream_checks, so that its stream files may be edited and still load.
  void ForgetStreamChecks() {
    const fs::path f = dir_ / kManifestFileName;
    static const std::regex kChecks(
        R"(,"stream_checks":\{("[a-z]+":\{"bytes":[0-9]+,"xxh64":"[0-9a-f]{16}"\},?){4}\})");
    WriteText(f, std::regex_replace(ReadText(f), kChecks, ""));
    ASSERT_EQ(ReadText(f).find("stream_checks"), std::string::npos);
  }
  fs::path TrialFile(const std::string& trial, const std::string& stream) const {
    return dir_ / "trials" / trial / (stream + ".csv");
  }
  // Loads and expects an InputError at exactly this place, with these words.
  void ExpectLoadError(const fs::path& file, std::size_t line, std::size_t column,
                       const std::vector<std::string>& words, unsigned threads = 1) {
    try {
      LoadStudy(dir_, {threads});
      ADD_FAILURE() << "LoadStudy did not throw";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string()) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      for (const std::string& w : words) EXPECT_THAT(e.what(), HasSubstr(w));
    }
  }

  fs::path dir_;
  Study study_;
};

const std::string kTrial = "P01-right-0";  // first trial of MakeStudy()

// ---------------------------------------------------------------------------
// Round trip

void ExpectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol, const std::string& what) {
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}
void ExpectSameRotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double tol, const std::string& what) {
  EXPECT_LE(std::min((a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(), (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff()),
            tol)
      << what;
}

TEST_F(StudyIoTest, SaveThenLoadGivesTheSameStudyToThePrintedPrecision) {
  SaveSmall();
  const LoadedStudy loaded = LoadStudy(dir_);
  const Study& s = loaded.study;
  EXPECT_EQ(s.name, study_.name);
  EXPECT_EQ(s.frame_rate, 120.0);
  EXPECT_EQ(scene::SceneToJson(s.scene), scene::SceneToJson(study_.scene));
  ASSERT_EQ(s.participants.size(), study_.participants.size());
  ASSERT_EQ(s.TrialCount(), study_.TrialCount());
  constexpr double kPrinted = 5e-7 + 1e-12;  // half of the last printed digit
  constexpr double kUnit = 2e-6;             // unit vectors/quaternions, printed then renormalized
  for (std::size_t p = 0; p < s.participants.size(); ++p) {
    EXPECT_EQ(s.participants[p].id, study_.participants[p].id);
    ASSERT_EQ(s.participants[p].blocks.size(), study_.participants[p].blocks.size());
    for (std::size_t b = 0; b < s.participants[p].blocks.size(); ++b) {
      const Block& got_block = s.participants[p].blocks[b];
      const Block& want_block = study_.participants[p].blocks[b];
      EXPECT_EQ(got_block.type, want_block.type);
      ASSERT_EQ(got_block.trials.size(), want_block.trials.size());
      for (std::size_t t = 0; t < got_block.trials.size(); ++t) {
        const Trial& got = got_block.trials[t];
        const Trial& want = want_block.trials[t];
        EXPECT_EQ(got.info.id, want.info.id);
        EXPECT_EQ(got.info.participant, want.info.participant);
        EXPECT_EQ(got.info.block, want.info.block);
        EXPECT_EQ(got.info.index, want.info.index);
        EXPECT_EQ(got.info.pick_target, want.info.pick_target);
        EXPECT_EQ(got.info.place_target, want.info.place_target);
        EXPECT_EQ(got.info.cue_color, want.info.cue_color);
        EXPECT_EQ(got.object_ids, want.object_ids);
        ASSERT_EQ(got.FrameCount(), want.FrameCount());
        for (std::size_t i = 0; i < got.FrameCount(); ++i) {
          const std::string at = got.info.id + " frame " + std::to_string(i);
          EXPECT_NEAR(got.time[i], want.time[i], kPrinted) << at;
          EXPECT_EQ(got.gaze[i].valid, want.gaze[i].valid) << at;
          ExpectNear(got.gaze[i].origin, want.gaze[i].origin, kPrinted, at + " gaze origin");
          if (want.gaze[i].valid) ExpectNear(got.gaze[i].direction, want.gaze[i].direction, kUnit, at + " gaze dir");
          EXPECT_NEAR(got.gaze[i].direction.norm(), 1.0, 1e-12) << at;
          ExpectNear(got.head[i].position, want.head[i].position, kPrinted, at + " head");
          ExpectSameRotation(got.head[i].orientation, want.head[i].orientation, kUnit, at + " head");
          for (Hand h : kBothHands) {
            EXPECT_EQ(got.hand(h, i).valid, want.hand(h, i).valid) << at;
            EXPECT_EQ(got.hand(h, i).trigger, want.hand(h, i).trigger) << at;
            ExpectNear(got.hand(h, i).pose.position, want.hand(h, i).pose.position, kPrinted, at + " hand");
            ExpectSameRotation(got.hand(h, i).pose.orientation, want.hand(h, i).pose.orientation, kUnit, at + " hand");
          }
          for (std::size_t k = 0; k < got.object_ids.size(); ++k) {
            ExpectNear(got.ObjectPose(i, k).position, want.ObjectPose(i, k).position, kPrinted, at + " object");
            ExpectSameRotation(got.ObjectPose(i, k).orientation, want.ObjectPose(i, k).orientation, kUnit,
                               at + " object");
          }
        }
      }
    }
  }
  // The default labels were saved; the trigger edges survive, so they also
  // equal the labels derived again from the loaded study.
  const Labels want = DefaultLabels(study_);
  ASSERT_EQ(loaded.labels.size(), want.size());
  ASSERT_EQ(DefaultLabels(s).size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(loaded.labels[i].trial, want[i].trial);
    EXPECT_EQ(loaded.labels[i].hand, want[i].hand);
    EXPECT_EQ(loaded.labels[i].phase, want[i].phase);
    EXPECT_NEAR(loaded.labels[i].start, want[i].start, kPrinted);
    EXPECT_NEAR(loaded.labels[i].end, want[i].end, kPrinted);
    EXPECT_EQ(loaded.labels[i].target, want[i].target);
    EXPECT_NEAR(DefaultLabels(s)[i].end, want[i].end, kPrinted);
  }
}

TEST_F(StudyIoTest, ParallelAndSerialLoadsAgree) {
  SaveSmall();
  const LoadedStudy one = LoadStudy(dir_, {1});
  const LoadedStudy two = LoadStudy(dir_, {2});
  ASSERT_EQ(one.study.TrialCount(), two.study.TrialCount());
  const Trial* a = one.study.FindTrial("P02-handover_rl-1");
  const Trial* b = two.study.FindTrial("P02-handover_rl-1");
  ASSERT_TRUE(a && b);
  for (std::size_t i = 0; i < a->FrameCount(); ++i) {
    EXPECT_EQ(a->hand(Hand::kLeft, i).pose.position, b->hand(Hand::kLeft, i).pose.position);
    EXPECT_EQ(a->gaze[i].direction, b->gaze[i].direction);
  }
}

TEST_F(StudyIoTest, InvalidGazeIsWrittenAsEmptyDirectionCells) {
  SaveSmall();
  const std::vector<std::string> lines = Lines(ReadText(TrialFile(kTrial, "gaze")));
  EXPECT_EQ(lines[0], "t,valid,origin_x,origin_y,origin_z,direction_x,direction_y,direction_z");
  const std::vector<std::string> blink = Cells(lines[1 + 8]);  // frame 8 is in the blink
  ASSERT_EQ(blink.size(), 8u);
  EXPECT_EQ(blink[1], "0");
  EXPECT_EQ(blink[5], "");
  EXPECT_EQ(blink[7], "");
  EXPECT_EQ(Cells(lines[1])[1], "1");
}

TEST_F(StudyIoTest, WithoutALabelsFileTheDefaultLabelsAreUsed) {
  SaveSmall();
  fs::remove(dir_ / kLabelsFileName);
  const LoadedStudy loaded = LoadStudy(dir_);
  EXPECT_EQ(loaded.labels.size(), DefaultLabels(loaded.study).size());
  EXPECT_FALSE(loaded.labels.empty());
}

TEST_F(StudyIoTest, SavingLabelsNeverRewritesRecordings) {
  SaveSmall();
  const fs::path gaze = TrialFile(kTrial, "gaze");
  const std::string before = ReadText(gaze);
  const auto mtime = fs::last_write_time(gaze);
  const auto manifest_mtime = fs::last_write_time(dir_ / kManifestFileName);
  Labels edited = DefaultLabels(study_);
  edited[0].end = 0.1;
  edited.push_back({kTrial, Hand::kLeft, Phase::kPlace, 0.05, 0.2, "b0"});
  SaveLabels(edited, dir_ / kLabelsFileName);
  EXPECT_EQ(ReadText(gaze), before);
  EXPECT_EQ(fs::last_write_time(gaze), mtime);
  EXPECT_EQ(fs::last_write_time(dir_ / kManifestFileName), manifest_mtime);
  const LoadedStudy loaded = LoadStudy(dir_);
  ASSERT_EQ(loaded.labels.size(), edited.size());
  EXPECT_DOUBLE_EQ(loaded.labels[0].end, 0.1);
  EXPECT_EQ(loaded.labels.back().target, "b0");
  EXPECT_EQ(loaded.labels.back().hand, Hand::kLeft);
}

TEST_F(StudyIoTest, SaveLeavesNoTemporaryFiles) {
  SaveSmall();
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "study.json" || name == "labels.csv" || e.path().extension() == ".csv") << name;
  }
  EXPECT_EQ(files, 2 + 4 * study_.TrialCount());
}

TEST_F(StudyIoTest, SaveRejectsTrialIdsThatAreNotFileNames) {
  Study s = MakeStudy(1, 1, 20);
  s.participants[0].blocks[0].trials[0].info.id = "../escape";
  EXPECT_THROW(SaveStudy(s, {}, dir_), std::invalid_argument);
}

TEST_F(StudyIoTest, SaveRejectsNonFiniteValues) {
  Study s = MakeStudy(1, 1, 20);
  s.participants[0].blocks[0].trials[0].head[3].position.x() = std::nan("");
  EXPECT_THROW(SaveStudy(s, {}, dir_), std::invalid_argument);
}

TEST_F(StudyIoTest, EmptyStudyRoundTrips) {
  Study s;
  s.name = "empty";
  s.scene = PaperScene();
  s.participants.push_back({"P01", {}});
  SaveStudy(s, {}, dir_);
  const LoadedStudy loaded = LoadStudy(dir_);
  EXPECT_EQ(loaded.study.name, "empty");
  ASSERT_EQ(loaded.study.participants.size(), 1u);
  EXPECT_EQ(loaded.study.TrialCount(), 0u);
  EXPECT_TRUE(loaded.labels.empty());
}

TEST_F(StudyIoTest, ObjectsStreamMayRecordNoObjectAndAcceptsSpacesAndABom) {
  SaveSmall();
  ForgetStreamChecks();
  WriteText(TrialFile(kTrial, "objects"), "\xEF\xBB\xBFt\n0\n 0.1 \n");
  const LoadedStudy loaded = LoadStudy(dir_);
  const Trial& t = *loaded.study.FindTrial(kTrial);
  EXPECT_TRUE(t.object_ids.empty());
  EXPECT_TRUE(t.object_poses.empty());
  EXPECT_EQ(t.FrameCount(), 40u);
}

// ---------------------------------------------------------------------------
// Alignment of streams recorded at other rates

// One trial of 13 frames at 120 Hz (t = 0 … 0.1 s); its streams are then
// replaced by hand-written ones.
class AlignmentTest : public StudyIoTest {
 protected:
  void SetUp() override {
    StudyIoTest::SetUp();
    std::mt19937_64 rng(7);
    study_.name = "align";
    study_.scene = PaperScene();
    Participant p;
    p.id = "P01";
    Block b;
    b.trials.push_back(MakeTrial("T", "P01", BlockType::kRight, 0, 13, rng));
    p.blocks.push_back(std::move(b));
    study_.participants.push_back(std::move(p));
    SaveStudy(study_, {}, dir_);
    ForgetStreamChecks();
  }
};

TEST_F(AlignmentTest, PositionsAreLinearQuaternionsSlerpedFlagsHeldAndEndsClamped) {
  // Hands at 100 Hz from t = 0.02 s to 0.08 s: x = 2t, rotation about z by
  // angle 5t (slerp is exact on a constant-rate rotation), trigger down from
  // the sample at 0.05 s on.
  std::string hands =
      "t,left_valid,left_trigger,left_x,left_y,left_z,left_qw,left_qx,left_qy,left_qz,"
      "right_valid,right_trigger,right_x,right_y,right_z,right_qw,right_qx,right_qy,right_qz\n";
  for (int j = 0; j <= 6; ++j) {
    std::string row;
    const double t = 0.02 + 0.01 * j;
    const double half = 2.5 * t;
    row += std::to_string(t) + ",1,0,0,0,0,1,0,0,0,";
    row += std::string("1,") + (t >= 0.05 - 1e-9 ? "1," : "0,") + std::to_string(2 * t) + ",0.1,0.2," +
           std::to_string(std::cos(half)) + ",0,0," + std::to_string(std::sin(half));
    hands += row + "\n";
  }
  WriteText(TrialFile("T", "hands"), hands);
  // Objects at 10 Hz, columns in a different column order than written by us.
  WriteText(TrialFile("T", "objects"),
            "a2_qw,a2_qx,a2_qy,a2_qz,t,a2_x,a2_y,a2_z\n"
            "1,0,0,0,0,0,0.4,0.1\n"
            "1,0,0,0,0.1,0.3,0.4,0.1\n");
  const LoadedStudy loaded = LoadStudy(dir_);
  const Trial& t = *loaded.study.FindTrial("T");
  ASSERT_EQ(t.FrameCount(), 13u);
  for (std::size_t i = 0; i < t.FrameCount(); ++i) {
    const double time = static_cast<double>(i) / 120.0;
    EXPECT_DOUBLE_EQ(t.time[i], time);
    const HandSample& r = t.hand(Hand::kRight, i);
    const double clamped = std::clamp(time, 0.02, 0.08);
    EXPECT_NEAR(r.pose.position.x(), 2 * clamped, 1e-6) << i;
    const Eigen::AngleAxisd aa(r.pose.orientation);
    EXPECT_NEAR(aa.angle() * aa.axis().z(), 5 * clamped, 1e-5) << i;
    // Hold-previous: frame i sees the trigger of the last sample at or before it.
    EXPECT_EQ(r.trigger, time >= 0.05 - 1e-6) << i;
    ASSERT_EQ(t.object_ids, std::vector<std::string>{"a2"});
    EXPECT_NEAR(t.ObjectPose(i, 0).position.x(), 3 * time, 1e-12) << i;
  }
}

TEST_F(AlignmentTest, GazeDirectionsAreRenormalizedAndInvalidSamplesHeld) {
  // Gaze at 60 Hz: unit directions at ±45° about z interpolate through y, to
  // unit length; an invalid sample (empty cells) is held, never interpolated.
  WriteText(TrialFile("T", "gaze"),
            "t,valid,origin_x,origin_y,origin_z,direction_x,direction_y,direction_z\n"
            "0,1,0,0,0.4,-0.70710678,0.70710678,0\n"
            "0.0166667,1,0.1,0,0.4,0.70710678,0.70710678,0\n"
            "0.0333333,0,0.2,0,0.4,,,\n"
            "0.05,1,0.3,0,0.4,nan,nan,nan\n"
            "0.0666667,1,0.4,0,0.4,0,0,2\n");
  // Row 5 is valid with NaN: rejected (see NanDirection…). Make it invalid here.
  SetCell(TrialFile("T", "gaze"), 5, 2, "0");
  const LoadedStudy loaded = LoadStudy(dir_);
  const Trial& t = *loaded.study.FindTrial("T");
  // Frame 1 (t = 1/120) lies half-way between the two first samples.
  EXPECT_TRUE(t.gaze[1].valid);
  ExpectNear(t.gaze[1].direction, Eigen::Vector3d::UnitY(), 1e-5, "half-way direction");
  EXPECT_NEAR(t.gaze[1].origin.x(), 0.05, 1e-6);
  // Frame 3 (t = 0.025) is after the valid sample at 1/60 whose successor is
  // invalid: held, not blended.
  EXPECT_TRUE(t.gaze[3].valid);
  ExpectNear(t.gaze[3].direction, Eigen::Vector3d(1, 1, 0).normalized(), 1e-6, "held direction");
  // Frames 4–7 hold the invalid samples; the direction stays a finite unit vector.
  for (int i = 4; i < 8; ++i) {
    EXPECT_FALSE(t.gaze[i].valid) << i;
    EXPECT_NEAR(t.gaze[i].direction.norm(), 1.0, 1e-12) << i;
  }
  // After the last sample: clamped to it, its direction normalized.
  ExpectNear(t.gaze[12].direction, Eigen::Vector3d::UnitZ(), 1e-12, "renormalized");
  EXPECT_TRUE(t.gaze[12].valid);
}

// ---------------------------------------------------------------------------
// Rejected input: exact file, line, column and key words

TEST_F(StudyIoTest, RejectsTruncatedRow) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  std::vector<std::string> lines = Lines(ReadText(f));
  std::vector<std::string> cells = Cells(lines[4]);
  cells.resize(5);
  lines[4] = Join(cells);
  WriteText(f, Unlines(lines));
  ExpectLoadError(f, 5, 6, {"truncated row", "5 cells", "header has 8"});
}

TEST_F(StudyIoTest, RejectsRowWithMoreCellsThanTheHeader) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  std::vector<std::string> lines = Lines(ReadText(f));
  lines[2] += ",0.5";
  WriteText(f, Unlines(lines));
  ExpectLoadError(f, 3, 9, {"9 cells", "header has 8"});
}

TEST_F(StudyIoTest, RejectsMissingColumn) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "hands");
  RemoveColumn(f, 3);  // left_trigger
  ExpectLoadError(f, 1, 0, {"missing column 'left_trigger'"});
}

TEST_F(StudyIoTest, RejectsUnknownColumn) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 1, 4, "origin_w");
  ExpectLoadError(f, 1, 4, {"unknown column 'origin_w'"});
}

TEST_F(StudyIoTest, RejectsDuplicateColumn) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  SetCell(f, 1, 3, "x");
  ExpectLoadError(f, 1, 3, {"duplicate column 'x'"});
}

TEST_F(StudyIoTest, RejectsUnknownObjectColumn) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "objects");
  SetCell(f, 1, 2, "zz9_x");  // not a scene object
  ExpectLoadError(f, 1, 2, {"unknown column 'zz9_x'"});
}

TEST_F(StudyIoTest, RejectsObjectWithMissingPoseColumn) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "objects");
  RemoveColumn(f, 8);  // a0_qz
  ExpectLoadError(f, 1, 0, {"missing column 'a0_qz'"});
}

TEST_F(StudyIoTest, RejectsNonNumericCell) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "hands");
  SetCell(f, 7, 5, "0.1x");
  ExpectLoadError(f, 7, 5, {"left_y", "expected a number", "'0.1x'"});
}

TEST_F(StudyIoTest, RejectsEmptyCellOutsideInvalidGazeDirection) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 10, 3, "");  // origin_x of an invalid (blink) sample
  ExpectLoadError(f, 10, 3, {"origin_x", "empty cell"});
}

TEST_F(StudyIoTest, RejectsNanInHeadPosition) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  SetCell(f, 4, 2, "NaN");
  ExpectLoadError(f, 4, 2, {"(x)", "NaN/Inf", "not allowed"});
}

TEST_F(StudyIoTest, RejectsInfInHandOrientation) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "hands");
  SetCell(f, 3, 17, "-inf");
  ExpectLoadError(f, 3, 17, {"right_qx", "NaN/Inf"});
}

TEST_F(StudyIoTest, RejectsNanDirectionOfAValidGazeSample) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 2, 7, "nan");
  ExpectLoadError(f, 2, 7, {"direction_y", "NaN/Inf", "only where valid is 0"});
}

TEST_F(StudyIoTest, AcceptsNanOrEmptyDirectionOfAnInvalidGazeSample) {
  SaveSmall();
  ForgetStreamChecks();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 9, 6, "NaN");  // frame 7: invalid; the other direction cells are empty
  SetCell(f, 9, 7, "nan");
  EXPECT_NO_THROW(LoadStudy(dir_));
}

TEST_F(StudyIoTest, RejectsFlagThatIsNotZeroOrOne) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 6, 2, "2");
  ExpectLoadError(f, 6, 2, {"valid", "expected 0 or 1"});
}

TEST_F(StudyIoTest, RejectsDuplicateTime) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "objects");
  const std::string t3 = Cells(Lines(ReadText(f))[2])[0];
  SetCell(f, 4, 1, t3);
  ExpectLoadError(f, 4, 1, {"duplicate time", "increase strictly"});
}

TEST_F(StudyIoTest, RejectsNonMonotonicTime) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "gaze");
  SetCell(f, 12, 1, "0.01");
  ExpectLoadError(f, 12, 1, {"non-monotonic", "before the previous row"});
}

TEST_F(StudyIoTest, RejectsZeroLengthQuaternion) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  for (int c = 5; c <= 8; ++c) SetCell(f, 6, c, "0");
  ExpectLoadError(f, 6, 5, {"zero-length quaternion"});
}

TEST_F(StudyIoTest, RejectsStreamWithoutSamples) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "head");
  WriteText(f, Lines(ReadText(f))[0] + "\n");
  ExpectLoadError(f, 2, 0, {"no samples"});
}

TEST_F(StudyIoTest, RejectsMissingStreamFile) {
  SaveSmall();
  const fs::path f = TrialFile("P02-right-1", "hands");
  fs::remove(f);
  ExpectLoadError(f, 0, 0, {"cannot open"});
}

TEST_F(StudyIoTest, ReportsTheFirstBadTrialWhateverTheThreadCount) {
  SaveSmall();
  const fs::path first = TrialFile("P01-handover_rl-1", "head");
  SetCell(first, 3, 2, "x");
  SetCell(TrialFile("P02-right-0", "head"), 3, 2, "x");
  SetCell(TrialFile("P02-handover_rl-1", "gaze"), 3, 2, "x");
  for (unsigned threads : {1u, 2u, 4u}) ExpectLoadError(first, 3, 2, {"expected a number"}, threads);
}

TEST_F(StudyIoTest, RejectsUnknownSchemaVersionAtItsLine) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"schema_version\": 1,";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 200);
  text.replace(at, key.size(), "\"schema_version\": 99,");
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at + key.find('1'));
  ExpectLoadError(f, pos.line, pos.column, {"schema_version", "unknown schema version 99"});
  EXPECT_EQ(pos.line, 3u);  // the manifest's own, not the embedded scene's
}

TEST_F(StudyIoTest, RejectsManifestThatIsNotJson) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  WriteText(f, "{\n  \"format\": \"intentscope-study\",\n  \"name\": ]\n}\n");
  ExpectLoadError(f, 3, 11, {"invalid JSON"});
}

TEST_F(StudyIoTest, RejectsManifestFieldOfTheWrongType) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"frames\":40";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"frames\":\"40\"");
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at + 9);
  ExpectLoadError(f, pos.line, pos.column, {"participants[0].blocks[0].trials[0].frames", "expected an integer"});
}

// ---------------------------------------------------------------------------
// Hostile and broken studies (issue 22): each refused with its place, none
// read outside the study, none allocating more than its files hold.

TEST_F(StudyIoTest, RefusesADeeplyNestedManifestWithoutExhaustingTheStack) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"name\": ";
  const std::size_t at = text.find(key) + key.size();
  text.replace(at, text.find(',', at) - at, std::string(100'000, '[') + std::string(100'000, ']'));
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at + 63);  // the 65th level; the manifest object is the 1st
  ExpectLoadError(f, pos.line, pos.column, {"invalid JSON", "nested deeper than 64 levels"});
}

TEST_F(StudyIoTest, RefusesANumberBeyondTheDoublesAtItsField) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"frame_rate\": ";
  const std::size_t at = text.find(key) + key.size();
  text.replace(at, text.find(',', at) - at, "1e400");
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at);
  ExpectLoadError(f, pos.line, pos.column, {"(frame_rate)", "1e400 is out of the range of a double"});
}

TEST_F(StudyIoTest, RefusesImplausibleManifestNumbers) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  const std::string saved = ReadText(f);
  const std::string field = "participants[0].blocks[0].trials[0]";
  for (const auto& [from, to, where] : {std::tuple{"\"start_time\":0.0", "\"start_time\":1e308", ".start_time"},
                                        std::tuple{"\"index\":0", "\"index\":4294967297", ".index"}}) {
    std::string text = saved;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, std::string(from).size(), to);
    WriteText(f, text);
    const TextPosition pos = PositionOfOffset(text, at + std::string(from).find(':') + 1);
    ExpectLoadError(f, pos.line, pos.column, {field + where, "expected a"});
  }
}

TEST_F(StudyIoTest, RefusesMoreFramesThanItsStreamsHoldBeforeAllocatingThem) {
  SaveSmall();
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"frames\":40";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"frames\":641");  // 40 rows per stream: at most 640 frames
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at + 9);
  ExpectLoadError(f, pos.line, pos.column, {"trials[0].frames", "641 frames", "40 rows", "16 frames per row"});
}

TEST_F(StudyIoTest, ReadsNothingOutsideTheStudyFolder) {
  SaveSmall();
  const fs::path outside = dir_.string() + "-outside";
  fs::create_directories(outside);
  WriteText(outside / "gaze.csv", "root:x:0:0:SECRET:/root:/bin/bash\n");
  const fs::path f = dir_ / kManifestFileName;
  std::string text = ReadText(f);
  const std::string key = "\"gaze\":\"trials/" + kTrial + "/gaze.csv\"";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::string escape = "\"gaze\":\"trials/../../" + outside.filename().string() + "/gaze.csv\"";
  text.replace(at, key.size(), escape);
  WriteText(f, text);
  const TextPosition pos = PositionOfOffset(text, at + 7);
  const std::string field = "participants[0].blocks[0].trials[0].streams.gaze";
  ExpectLoadError(f, pos.line, pos.column, {field, "outside the study folder"});
  try {
    LoadStudy(dir_);
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("SECRET")));
  }

  // A symlink inside that leads outside is refused the same way.
  SaveSmall();
  fs::remove(TrialFile(kTrial, "gaze"));
  fs::create_symlink(outside / "gaze.csv", TrialFile(kTrial, "gaze"));
  const std::string saved = ReadText(f);
  const TextPosition link = PositionOfOffset(saved, saved.find("\"gaze\":\"trials/" + kTrial) + 7);
  ExpectLoadError(f, link.line, link.column, {field, "'trials/" + kTrial + "/gaze.csv' lies outside"});
  fs::remove_all(outside);
}

TEST_F(StudyIoTest, ReadsOnlyRegularFiles) {
  SaveSmall();
  const fs::path gaze = TrialFile(kTrial, "gaze");
  fs::remove(gaze);
  fs::create_directory(gaze);  // was a bare std::bad_alloc
  ExpectLoadError(gaze, 0, 0, {"a directory (expected a regular file)"});
  fs::remove(gaze);
  ASSERT_EQ(::mkfifo(gaze.c_str(), 0600), 0);  // used to wait for a writer forever
  ExpectLoadError(gaze, 0, 0, {"a FIFO (expected a regular file)"});
  fs::remove(gaze);
  fs::create_symlink("/dev/zero", gaze);  // used to read 4.3 GB
  const std::string manifest = ReadText(dir_ / kManifestFileName);
  const TextPosition pos = PositionOfOffset(manifest, manifest.find("\"gaze\":\"trials/" + kTrial) + 7);
  ExpectLoadError(dir_ / kManifestFileName, pos.line, pos.column, {"outside the study folder"});
}

TEST_F(StudyIoTest, RefusesAStreamBeyondTheSizeLimitWithoutReadingIt) {
  SaveSmall();
  const fs::path head = TrialFile(kTrial, "head");
  fs::resize_file(head, (std::uintmax_t{256} << 20) + 1);  // sparse
  ExpectLoadError(head, 0, 0, {"larger than the limit of 256 MiB"});
}

TEST_F(StudyIoTest, QuotesAHugeBadCellShortened) {
  SaveSmall();
  const fs::path f = TrialFile(kTrial, "hands");
  SetCell(f, 4, 5, std::string(10'000'000, '7') + "x");
  ExpectLoadError(f, 4, 5, {"left_y", "out-of-range value '7777", "…"});
  try {
    LoadStudy(dir_);
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);  // was 10.5 MB
  }
}

TEST_F(StudyIoTest, RefusesImplausibleValuesAtTheirCell) {
  // What `info` accepted and `features` then failed on, far from the cause.
  SaveSmall();
  const fs::path hands = TrialFile(kTrial, "hands");
  SetCell(hands, 5, 13, "1e308");  // right_x
  ExpectLoadError(hands, 5, 13, {"right_x", "1e308 is outside the plausible range -1000 … 1000"});
  SaveSmall();
  const fs::path head = TrialFile(kTrial, "head");
  SetCell(head, 3, 5, "1e300");  // qw
  ExpectLoadError(head, 3, 5, {"qw", "plausible range"});
  SaveSmall();
  const fs::path gaze = TrialFile(kTrial, "gaze");
  SetCell(gaze, 2, 1, "-2e6");  // t
  ExpectLoadError(gaze, 2, 1, {"(t)", "plausible range -1e+06 … 1e+06"});
}

TEST_F(StudyIoTest, AcceptsBlankLinesAfterTheLastRowOnly) {
  SaveSmall();
  ForgetStreamChecks();
  const fs::path gaze = TrialFile(kTrial, "gaze");
  const std::string text = ReadText(gaze);
  WriteText(gaze, text + "\n\n  \r\n");
  WriteText(dir_ / kLabelsFileName, ReadText(dir_ / kLabelsFileName) + "\r\n\n");
  EXPECT_NO_THROW(LoadStudy(dir_));
  std::vector<std::string> lines = Lines(text);
  lines.insert(lines.begin() + 5, "");
  WriteText(gaze, Unlines(lines));
  ExpectLoadError(gaze, 6, 2, {"truncated row"});
}

TEST_F(StudyIoTest, ReportsAStreamFileEditedOrTakenFromAnotherSaveByName) {
  // `simulate` killed while saving over a study used to leave one that mixed
  // two saves' trials and loaded without a word.
  SaveSmall();
  Study other = MakeStudy();
  other.participants[0].blocks[0].trials[0].head[5].position.x() += 0.01;
  const fs::path other_dir = dir_.string() + "-other";
  SaveStudy(other, DefaultLabels(other), other_dir);
  fs::copy_file(other_dir / "trials" / kTrial / "head.csv", TrialFile(kTrial, "head"),
                fs::copy_options::overwrite_existing);
  fs::remove_all(other_dir);
  ExpectLoadError(TrialFile(kTrial, "head"), 0, 0,
                  {"not the one the manifest recorded", "edited, or comes from another save", "stream_checks"});
  SaveSmall();
  SetCell(TrialFile(kTrial, "gaze"), 5, 3, "0.5");  // a plausible edit by hand
  ExpectLoadError(TrialFile(kTrial, "gaze"), 0, 0, {"not the one the manifest recorded"});
  ForgetStreamChecks();  // as in a study from before the checks: it loads
  EXPECT_DOUBLE_EQ(LoadStudy(dir_).study.FindTrial(kTrial)->gaze[3].origin.x(), 0.5);
}

// Every file of `dir` (relative path → contents).
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadText(e.path());
  return files;
}

TEST_F(StudyIoTest, ASaveThatFailsLeavesTheOldStudyWhole) {
  SaveSmall();
  const auto before = Snapshot(dir_);
  Study changed = MakeStudy();
  for (Participant& p : changed.participants)
    for (Block& b : p.blocks)
      for (Trial& t : b.trials) t.head[0].position.x() += 0.25;
  changed.participants.back().blocks.back().trials.back().head[3].position.x() = std::nan("");
  EXPECT_THROW(SaveStudy(changed, DefaultLabels(changed), dir_), std::invalid_argument);
  EXPECT_EQ(Snapshot(dir_), before);  // was: the trials written before the bad one replaced
  for (const auto& e : fs::directory_iterator(dir_.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(dir_.filename().string() + ".tmp-"), std::string::npos)
        << "staging folder left: " << e.path();
}

TEST_F(StudyIoTest, SavingOverAStudyKeepsWhatElseItsFolderHoldsAndReplacesItsTrials) {
  SaveSmall();
  fs::create_directories(dir_ / "labels");
  WriteText(dir_ / "labels" / "v1.csv", "trial,hand,phase,start,end,target\n");
  WriteText(dir_ / "notes.txt", "participant 2 sneezed");
  fs::create_directories(dir_ / "trials" / "OLD");
  WriteText(dir_ / "trials" / "OLD" / "gaze.csv", "t\n");
  Study one = MakeStudy(1, 1, 30);
  SaveStudy(one, DefaultLabels(one), dir_);
  EXPECT_EQ(ReadText(dir_ / "labels" / "v1.csv"), "trial,hand,phase,start,end,target\n");
  EXPECT_EQ(ReadText(dir_ / "notes.txt"), "participant 2 sneezed");
  EXPECT_FALSE(fs::exists(dir_ / "trials" / "OLD"));  // a trial of no study
  EXPECT_FALSE(fs::exists(dir_ / "trials" / "P02-right-0"));
  EXPECT_EQ(LoadStudy(dir_).study.TrialCount(), 2u);
}

TEST_F(StudyIoTest, SaveRefusesToReplaceAFolderThatIsNotAStudy) {
  fs::create_directories(dir_);
  WriteText(dir_ / "thesis.tex", "\\documentclass{book}");
  const Study s = MakeStudy(1, 1, 20);
  EXPECT_THROW(SaveStudy(s, DefaultLabels(s), dir_), std::runtime_error);
  EXPECT_EQ(ReadText(dir_ / "thesis.tex"), "\\documentclass{book}");
  EXPECT_FALSE(fs::exists(dir_ / kManifestFileName));
}

// Labels -------------------------------------------------------------------

class LabelsIoTest : public StudyIoTest {
 protected:
  void SetUp() override {
    StudyIoTest::SetUp();
    SaveSmall();
    file_ = dir_ / kLabelsFileName;
  }
  void WriteLabel(const std::string& row) {
    WriteText(file_, "trial,hand,phase,start,end,target\n" + kTrial + ",right,pick,0,0.1,a2\n" + row + "\n");
  }
  fs::path file_;
};

TEST_F(LabelsIoTest, RejectsOverlappingAndDuplicateSegmentsAsLabelsCheckDoes) {
  WriteLabel(kTrial + ",right,pick,0.05,0.2,a2");  // contradicts nothing but overlaps line 2
  ExpectLoadError(file_, 3, 4, {"start", "no overlap", "overlaps the pick a2", "line 2", "labels check"});
  WriteLabel(kTrial + ",right,pick,0,0.1,a2");  // a duplicate
  ExpectLoadError(file_, 3, 4, {"no overlap"});
  WriteLabel(kTrial + ",left,pick,0,0.1,a2");  // the other hand: fine
  EXPECT_NO_THROW(LoadStudy(dir_));
  WriteLabel(kTrial + ",right,place,0.1,0.2,b4");  // touching: fine
  EXPECT_NO_THROW(LoadStudy(dir_));
}

TEST_F(LabelsIoTest, RejectsLabelOfAMissingTrial) {
  WriteLabel("P09-right-0,right,pick,0,0.1,a2");
  ExpectLoadError(file_, 3, 1, {"no trial 'P09-right-0'"});
}

TEST_F(LabelsIoTest, RejectsLabelEndingAfterTheTrial) {
  WriteLabel(kTrial + ",right,place,0.1,0.5,b4");  // the trial lasts 39/120 s
  ExpectLoadError(file_, 3, 5, {"end 0.5", "after the trial's last frame"});
}

TEST_F(LabelsIoTest, RejectsLabelStartingBeforeTheTrial) {
  WriteLabel(kTrial + ",right,place,-0.2,0.1,b4");
  ExpectLoadError(file_, 3, 4, {"start -0.2", "before the trial's first frame"});
}

TEST_F(LabelsIoTest, RejectsLabelWithEndNotAfterStart) {
  WriteLabel(kTrial + ",right,place,0.2,0.2,b4");
  ExpectLoadError(file_, 3, 5, {"not after start"});
}

TEST_F(LabelsIoTest, RejectsUnknownTarget) {
  WriteLabel(kTrial + ",right,place,0.1,0.2,a3");  // a pickable is no place target
  ExpectLoadError(file_, 3, 6, {"unknown target 'a3'", "placeable"});
}

TEST_F(LabelsIoTest, AcceptsTheOtherHandsGripperAsPlaceTarget) {
  // A hand-over relabeled as the giver placing into the receiver (SPEC §10).
  WriteLabel(kTrial + ",right,place,0.1,0.2,hand_left");
  const LoadedStudy loaded = LoadStudy(dir_, {1});
  ASSERT_EQ(loaded.labels.size(), 2u);
  EXPECT_EQ(loaded.labels[1].target, "hand_left");
  EXPECT_EQ(loaded.labels[1].phase, Phase::kPlace);
}

TEST_F(LabelsIoTest, RejectsOwnGripperAndGripperAsPickTarget) {
  WriteLabel(kTrial + ",right,place,0.1,0.2,hand_right");  // a hand does not place into itself
  ExpectLoadError(file_, 3, 6, {"unknown target 'hand_right'", "other hand's gripper"});
  WriteLabel(kTrial + ",right,pick,0.1,0.2,hand_left");
  ExpectLoadError(file_, 3, 6, {"unknown target 'hand_left'", "pickable"});
}

TEST(LabelTargets, FollowTheKindAndTheHand) {
  const scene::Scene scene = PaperScene();
  EXPECT_TRUE(IsValidTarget(scene, "a0", Hand::kLeft, Phase::kPick));
  EXPECT_FALSE(IsValidTarget(scene, "b0", Hand::kLeft, Phase::kPick));
  EXPECT_TRUE(IsValidTarget(scene, "b0", Hand::kLeft, Phase::kPlace));
  EXPECT_TRUE(IsValidTarget(scene, "hand_right", Hand::kLeft, Phase::kPlace));
  EXPECT_FALSE(IsValidTarget(scene, "hand_left", Hand::kLeft, Phase::kPlace));
  EXPECT_FALSE(IsValidTarget(scene, "table", Hand::kLeft, Phase::kPlace));
  EXPECT_FALSE(IsValidTarget(scene, "nothing", Hand::kRight, Phase::kPick));
}

TEST_F(LabelsIoTest, RejectsUnknownHand) {
  WriteLabel(kTrial + ",both,pick,0,0.1,a2");
  ExpectLoadError(file_, 3, 2, {"unknown hand 'both'"});
}

TEST_F(LabelsIoTest, RejectsUnknownPhase) {
  WriteLabel(kTrial + ",left,reach,0,0.1,a2");
  ExpectLoadError(file_, 3, 3, {"unknown phase 'reach'"});
}

TEST_F(LabelsIoTest, RejectsNonNumericTime) {
  WriteLabel(kTrial + ",left,pick,zero,0.1,a2");
  ExpectLoadError(file_, 3, 4, {"expected a number", "'zero'"});
}

TEST_F(LabelsIoTest, RejectsTruncatedAndUnknownColumns) {
  WriteLabel(kTrial + ",left,pick,0");
  ExpectLoadError(file_, 3, 5, {"truncated row"});
  WriteText(file_, "trial,hand,phase,begin,end,target\n");
  ExpectLoadError(file_, 1, 4, {"unknown column 'begin'"});
}

TEST_F(LabelsIoTest, LoadLabelsAcceptsColumnsInAnyOrder) {
  WriteText(file_, "target,trial,phase,hand,end,start\r\na2," + kTrial + ",pick,left,0.1,0.05\r\n");
  const Labels l = LoadLabels(file_, study_);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].hand, Hand::kLeft);
  EXPECT_DOUBLE_EQ(l[0].start, 0.05);
  EXPECT_DOUBLE_EQ(l[0].end, 0.1);
}

// ---------------------------------------------------------------------------
// Cell rules and helpers

std::string Exponent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9e", v);
  return buf;
}

std::string Decimal(double v) {
  std::string s;
  AppendDecimal(s, v);
  return s;
}

TEST(CsvCellsTest, DecimalsArePrintedWithSixPlacesAndNoTrailingZeros) {
  EXPECT_EQ(Decimal(0.0), "0");
  EXPECT_EQ(Decimal(-0.0), "0");
  EXPECT_EQ(Decimal(1.0), "1");
  EXPECT_EQ(Decimal(0.25), "0.25");
  EXPECT_EQ(Decimal(-0.15), "-0.15");
  EXPECT_EQ(Decimal(1.0 / 120.0), "0.008333");
  EXPECT_EQ(Decimal(0.0000004), "0");
  EXPECT_EQ(Decimal(-0.0000006), "-0.000001");
  EXPECT_EQ(Decimal(12.3456789), "12.345679");
  EXPECT_EQ(Decimal(1e13), "10000000000000.000000");
}

TEST(CsvCellsTest, NumberCellsFollowFromChars) {
  double v = 0.0;
  EXPECT_EQ(ParseNumberCell("+1.5", v), CellParse::kOk);
  EXPECT_EQ(v, 1.5);
  EXPECT_EQ(ParseNumberCell("-2e-3", v), CellParse::kOk);
  EXPECT_EQ(v, -2e-3);
  EXPECT_EQ(ParseNumberCell("", v), CellParse::kEmpty);
  EXPECT_EQ(ParseNumberCell("1.5.2", v), CellParse::kNotNumber);
  EXPECT_EQ(ParseNumberCell("inf", v), CellParse::kNotFinite);
  EXPECT_EQ(ParseNumberCell("1e999", v), CellParse::kNotFinite);
  EXPECT_EQ(TrimCell("  0.5\t"), "0.5");
}

// The parser's fast path (plain decimals) must give the very double
// std::from_chars gives; cells it does not handle (exponents, '+', spaces,
// long mantissas, words) go the general way. Both must agree.
TEST(CsvCellsTest, FastAndGeneralPathsGiveTheDoublesOfFromChars) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> value(-50.0, 50.0);
  const std::vector<ColumnSpec> layout = {
      {"t", CellKind::kTime}, {"v", CellKind::kNumber}, {"w", CellKind::kNumber}, {"f", CellKind::kBool}};
  std::string text = "t,v,w,f\n";
  std::vector<std::string> cells_v, cells_w;
  for (int i = 0; i < 2000; ++i) {
    std::string v, w;
    AppendDecimal(v, value(rng));
    switch (i % 5) {  // every fifth row has a cell only the general path reads
      case 0:
        w = Exponent(value(rng));
        break;
      case 1:
        w = " " + v;
        break;
      case 2:
        w = "+" + v;
        break;
      case 3:
        w = "0.1234567890123456789";
        break;
      default:
        AppendDecimal(w, value(rng) * 1e-4);
        break;
    }
    cells_v.push_back(v);
    cells_w.push_back(w);
    text += std::to_string(i) + "," + v + "," + w + "," + (i % 2 ? (i % 3 ? "1" : "true") : "0") + "\n";
  }
  CsvTable table;
  ParseCsv("mixed.csv", text, layout, -1, table);
  ASSERT_EQ(table.rows, 2000u);
  for (std::size_t i = 0; i < table.rows; ++i) {
    double v = 0.0, w = 0.0;
    ASSERT_EQ(ParseNumberCell(TrimCell(cells_v[i]), v), CellParse::kOk);
    ASSERT_EQ(ParseNumberCell(TrimCell(cells_w[i]), w), CellParse::kOk) << cells_w[i];
    EXPECT_EQ(table.values[i * 4 + 0], static_cast<double>(i));
    EXPECT_EQ(table.values[i * 4 + 1], v) << cells_v[i];
    EXPECT_EQ(table.values[i * 4 + 2], w) << cells_w[i];
    EXPECT_EQ(table.values[i * 4 + 3], i % 2 ? 1.0 : 0.0);
  }
}

TEST(JsonLocateTest, FindsNestedValuesAndTheDeepestExistingParent) {
  const std::string text = "{\n  \"a\": [\n    {\"b\": 1},\n    {\"b\": 2, \"c\": \"x,]\"}\n  ]\n}\n";
  EXPECT_EQ(LocateJsonPath(text, "a[1].b").line, 4u);
  EXPECT_EQ(LocateJsonPath(text, "a[1].b").column, 11u);
  EXPECT_EQ(LocateJsonPath(text, "a[1].c").column, 19u);
  EXPECT_EQ(LocateJsonPath(text, "a[0].missing").line, 3u);  // the object holding it
  EXPECT_EQ(LocateJsonPath(text, "").line, 1u);
}

}  // namespace
}  // namespace intentscope::study
