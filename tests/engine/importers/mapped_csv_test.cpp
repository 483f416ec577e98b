#include "engine/importers/mapped_csv.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/features/feature_csv.h"
#include "engine/features/study_features.h"
#include "engine/sim/simulate.h"
#include "engine/study/study_io.h"
#include "tests/engine/importers/unity_layout.h"

namespace intentscope::importers {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using intentscope::testing::WriteText;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("intentscope-import-{}-{}", name, ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Replace(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = ReadText(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  WriteText(file, text);
}

const study::Study& Simulated() {
  static const study::Study s = [] {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene();
    options.participants = 1;
    options.trials_per_block = 2;
    options.seed = 7;
    return sim::SimulateStudy(options);
  }();
  return s;
}

std::vector<const study::Trial*> Trials(const study::Study& s) { return features::TrialsInOrder(s); }

// ------------------------------------------------------------------ round trip

TEST(MappedCsvRoundTripTest, UnityLayoutGivesTheSimulatedStreamsBack) {
  const fs::path dir = TempDir("unity");
  const study::Study& original = Simulated();
  const fs::path mapping = testing::WriteUnityLayout(original, dir);
  const ImportedStudy imported = ReadMappedCsv(mapping);
  const study::Study& s = imported.study;

  ASSERT_EQ(s.participants.size(), original.participants.size());
  ASSERT_EQ(s.TrialCount(), original.TrialCount());
  EXPECT_EQ(s.frame_rate, original.frame_rate);
  const auto a = Trials(original), b = Trials(s);
  double worst = 0.0;
  auto near = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    worst = std::max(worst, (x - y).cwiseAbs().maxCoeff());
  };
  auto near_q = [&](const Eigen::Quaterniond& x, const Eigen::Quaterniond& y) {
    worst = std::max(worst, std::min((x.coeffs() - y.coeffs()).cwiseAbs().maxCoeff(),
                                     (x.coeffs() + y.coeffs()).cwiseAbs().maxCoeff()));
  };
  for (std::size_t t = 0; t < a.size(); ++t) {
    const study::Trial& x = *a[t];
    const study::Trial& y = *b[t];
    SCOPED_TRACE(x.info.id);
    EXPECT_EQ(y.info.id, x.info.id);
    EXPECT_EQ(y.info.participant, x.info.participant);
    EXPECT_EQ(y.info.block, x.info.block);
    EXPECT_EQ(y.info.index, x.info.index);
    EXPECT_EQ(y.info.pick_target, x.info.pick_target);
    EXPECT_EQ(y.info.place_target, x.info.place_target);
    EXPECT_EQ(y.info.cue_color, x.info.cue_color);
    ASSERT_EQ(y.FrameCount(), x.FrameCount());
    ASSERT_EQ(y.object_ids, x.object_ids);
    for (std::size_t i = 0; i < x.FrameCount(); ++i) {
      worst = std::max(worst, std::abs(y.time[i] - x.time[i]));
      EXPECT_EQ(y.gaze[i].valid, x.gaze[i].valid);
      near(y.gaze[i].origin, x.gaze[i].origin);
      if (x.gaze[i].valid) near(y.gaze[i].direction, x.gaze[i].direction);
      near(y.head[i].position, x.head[i].position);
      near_q(y.head[i].orientation, x.head[i].orientation);
      for (Hand h : kBothHands) {
        EXPECT_EQ(y.hand(h, i).valid, x.hand(h, i).valid);
        EXPECT_EQ(y.hand(h, i).trigger, x.hand(h, i).trigger);
        if (!x.hand(h, i).valid) continue;
        near(y.hand(h, i).pose.position, x.hand(h, i).pose.position);
        near_q(y.hand(h, i).pose.orientation, x.hand(h, i).pose.orientation);
      }
      for (std::size_t k = 0; k < x.object_ids.size(); ++k) {
        near(y.ObjectPose(i, k).position, x.ObjectPose(i, k).position);
        near_q(y.ObjectPose(i, k).orientation, x.ObjectPose(i, k).orientation);
      }
    }
  }
  EXPECT_LE(worst, 1e-9);
  // The labels: the default ones of the triggers, as the simulated study's.
  const study::Labels expected = study::DefaultLabels(original);
  ASSERT_EQ(imported.labels.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(imported.labels[i].target, expected[i].target);
    EXPECT_NEAR(imported.labels[i].start, expected[i].start, 1e-9);
    EXPECT_NEAR(imported.labels[i].end, expected[i].end, 1e-9);
  }
  // Every stream used every row.
  for (const StreamSummary& st : imported.summary.streams) {
    EXPECT_EQ(st.used, st.rows) << st.stream;
    EXPECT_TRUE(st.dropped.empty()) << st.stream;
  }
  fs::remove_all(dir);
}

TEST(MappedCsvRoundTripTest, FeaturesAreByteIdentical) {
  const fs::path dir = TempDir("unity-features");
  const study::Study& original = Simulated();
  const ImportedStudy imported = ReadMappedCsv(testing::WriteUnityLayout(original, dir));
  const study::Labels labels = study::DefaultLabels(original);
  const auto a = features::ComputeStudyFeatures(original, features::HandChoice::kActing, &labels);
  const auto b = features::ComputeStudyFeatures(imported.study, features::HandChoice::kActing, &imported.labels);
  const std::string csv_a = features::FeatureCsv(a.tables), csv_b = features::FeatureCsv(b.tables);
  EXPECT_GT(csv_a.size(), 10000u);
  EXPECT_TRUE(csv_a == csv_b) << "the feature CSVs differ";
  fs::remove_all(dir);
}

TEST(MappedCsvRoundTripTest, WrittenStudyLoadsAndSourcesAreUntouched) {
  const fs::path dir = TempDir("unity-write");
  const fs::path mapping = testing::WriteUnityLayout(Simulated(), dir / "src");
  const std::string before = ReadText(dir / "src" / "logs" / "P01-right-00" / "hands.csv");
  std::vector<std::string> stages;
  const ImportSummary summary =
      ImportMappedCsv(mapping, dir / "study", {}, {}, [&](std::size_t, std::size_t, std::string_view stage) {
        if (stages.empty() || stages.back() != stage) stages.emplace_back(stage);
      });
  EXPECT_FALSE(summary.cancelled);
  EXPECT_EQ(summary.study, fs::absolute(dir / "study").lexically_normal());
  EXPECT_THAT(stages, ::testing::ElementsAre("reading", "writing"));
  const study::LoadedStudy loaded = study::LoadStudy(dir / "study");
  EXPECT_EQ(loaded.study.TrialCount(), Simulated().TrialCount());
  EXPECT_EQ(ReadText(dir / "src" / "logs" / "P01-right-00" / "hands.csv"), before);
  const auto record = ReadImportRecord(dir / "study");
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->format, "mapped");
  EXPECT_FALSE(record->labels_derived);
  // No temporary folder is left beside the study.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("importing")));
  fs::remove_all(dir);
}

// ------------------------------------------------------------------ a ROS-style log

// A small hand-written log: ROS axes (x forward, y left, z up), metres,
// quaternions x y z w, times in ns since an epoch, the gaze in the head
// frame; one object and both targets.
struct RosLog {
  fs::path dir;
  fs::path mapping;

  explicit RosLog(const std::string& name) : dir(TempDir(name)) {
    WriteText(dir / "scene.json", R"({"schema_version": 1, "name": "ros-demo", "objects": [
      {"id": "cup", "kind": "pickable", "shape": {"type": "cylinder", "radius": 0.04, "height": 0.1}, "position": [0, 0.4, 0.05]},
      {"id": "tray", "kind": "placeable", "shape": {"type": "box", "size": [0.2, 0.2, 0.01]}, "position": [0.3, 0.4, 0.005]},
      {"id": "hand_right", "kind": "hand", "hand": "right", "shape": {"type": "box", "size": [0.08, 0.08, 0.14]}, "position": [0.2, 0, 0.1]}]})");
    // 3 samples at 10 Hz; the head at 1.2 m looking along ROS +x (= study +y).
    WriteText(dir / "tf.csv",
              "stamp,head_x,head_y,head_z,head_qx,head_qy,head_qz,head_qw,hand_x,hand_y,hand_z,hand_qx,hand_qy,hand_qz,"
              "hand_qw,grip,cup_x,cup_y,cup_z,cup_qx,cup_qy,cup_qz,cup_qw\n"
              "1000000000000,-0.3,0,1.2,0,0,0,1,0.1,-0.2,0.1,0,0,0,1,0,0.4,0,0.05,0,0,0,1\n"
              "1000100000000,-0.3,0,1.2,0,0,0,1,0.2,-0.1,0.1,0,0,0,1,1,0.4,0,0.05,0,0,0,1\n"
              "1000200000000,-0.3,0,1.2,0,0,0,1,0.3,0,0.1,0,0,0,1,1,0.45,0,0.06,0,0,0,1\n");
    WriteText(dir / "gaze.csv",
              "stamp,gx,gy,gz,conf\n"
              "1000000000000,1,0,0,1\n"
              "1000100000000,0.8,0,-0.6,1\n"
              "1000200000000,0,0,0,0\n");
    mapping = dir / "mapping.json";
    WriteText(mapping, R"({"format": "intentscope-mapping", "schema_version": 1, "scene": "scene.json",
      "defaults": {"time_unit": "ns", "length_unit": "m", "quaternion_order": "xyzw", "axes": "ros",
                   "transform": {"translation": [0, 0, -0.75]}},
      "streams": {
        "gaze": {"file": "gaze.csv", "time": "stamp", "direction": ["gx", "gy", "gz"], "valid": "conf", "frame": "head"},
        "head": {"file": "tf.csv", "time": "stamp", "position": ["head_x", "head_y", "head_z"],
                 "quaternion": ["head_qx", "head_qy", "head_qz", "head_qw"]},
        "right_hand": {"file": "tf.csv", "time": "stamp", "position": ["hand_x", "hand_y", "hand_z"],
                       "quaternion": ["hand_qx", "hand_qy", "hand_qz", "hand_qw"], "trigger": "grip"},
        "objects": {"cup": {"file": "tf.csv", "time": "stamp", "position": ["cup_x", "cup_y", "cup_z"],
                            "quaternion": ["cup_qx", "cup_qy", "cup_qz", "cup_qw"]}}},
      "trials": [{"id": "run1", "participant": "S1", "block": "right", "pick_target": "cup", "place_target": "tray"}]})");
  }
  ~RosLog() { fs::remove_all(dir); }
};

TEST(MappedCsvRosTest, AxesUnitsAndHeadFrameGaze) {
  RosLog log("ros");
  MappedCsvOptions options;
  options.frame_rate = 20.0;
  const ImportedStudy imported = ReadMappedCsv(log.mapping, options);
  ASSERT_EQ(imported.study.TrialCount(), 1u);
  const study::Trial& t = imported.study.participants.at(0).blocks.at(0).trials.at(0);
  EXPECT_EQ(t.info.participant, "S1");
  ASSERT_EQ(t.FrameCount(), 5u);  // 0.2 s at 20 Hz
  EXPECT_NEAR(t.time[4], 0.2, 1e-12);
  // ROS (−0.3, 0, 1.2) → study (0, −0.3, 1.2), then 0.75 m down.
  EXPECT_TRUE(t.head[0].position.isApprox(Eigen::Vector3d(0, -0.3, 0.45), 1e-12));
  // Gaze along the head's ROS +x = study +y; then 36.87° down.
  EXPECT_TRUE(t.gaze[0].direction.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(t.gaze[2].direction.isApprox(Eigen::Vector3d(0, 0.8, -0.6), 1e-12));
  EXPECT_TRUE(t.gaze[0].origin.isApprox(t.head[0].position, 1e-12));
  EXPECT_FALSE(t.gaze[4].valid);  // confidence 0
  // Hand: ROS (0.1, −0.2, 0.1) → study (0.2, 0.1, 0.1 − 0.75); midway interpolated.
  EXPECT_TRUE(t.hand(Hand::kRight, 0).pose.position.isApprox(Eigen::Vector3d(0.2, 0.1, -0.65), 1e-12));
  EXPECT_TRUE(t.hand(Hand::kRight, 1).pose.position.isApprox(Eigen::Vector3d(0.15, 0.15, -0.65), 1e-12));
  EXPECT_FALSE(t.hand(Hand::kLeft, 0).valid);  // no left hand stream
  EXPECT_FALSE(t.hand(Hand::kRight, 1).trigger);
  EXPECT_TRUE(t.hand(Hand::kRight, 2).trigger);
  // The default labels from the trigger: pick until the press.
  ASSERT_GE(imported.labels.size(), 1u);
  EXPECT_EQ(imported.labels[0].target, "cup");
  EXPECT_NEAR(imported.labels[0].end, 0.1, 1e-9);
  const std::vector<std::string> lines = SummaryLines(imported.summary);
  EXPECT_THAT(lines, ::testing::Contains(HasSubstr("run1 gaze: 3 rows, 3 used (1 invalid); nothing dropped")));
}

TEST(MappedCsvRosTest, GazePointSeparateTriggerStreamAndLabelsFile) {
  RosLog log("ros-point");
  // The gaze as a world point (ROS axes, cm) seen from a world origin.
  WriteText(log.dir / "gaze.csv",
            "stamp,ox,oy,oz,px,py,pz\n"
            "1000000000000,-30,0,120,100,0,120\n"
            "1000200000000,-30,0,120,-30,-50,120\n");
  Replace(
      log.mapping,
      R"("gaze": {"file": "gaze.csv", "time": "stamp", "direction": ["gx", "gy", "gz"], "valid": "conf", "frame": "head"},)",
      R"("gaze": {"file": "gaze.csv", "time": "stamp", "length_unit": "cm", "origin": ["ox", "oy", "oz"], "point": ["px", "py", "pz"]},
             "right_trigger": {"file": "buttons.csv", "time": "t_ms", "time_unit": "ms", "time_offset": 1000, "value": "pressure", "threshold": 0.3},)");
  WriteText(log.dir / "buttons.csv", "t_ms,pressure\n0,0\n120,0.9\n180,0.1\n");
  Replace(log.mapping, R"("trials": [)", R"("labels": "labels.csv", "trials": [)");
  WriteText(log.dir / "labels.csv",
            "trial,hand,phase,start,end,target\nrun1,right,pick,0,0.15,cup\nrun1,right,place,0.15,0.2,tray\n");
  MappedCsvOptions options;
  options.frame_rate = 20.0;
  const ImportedStudy imported = ReadMappedCsv(log.mapping, options);
  const study::Trial& t = imported.study.participants.at(0).blocks.at(0).trials.at(0);
  // Origin ROS (−0.3, 0, 1.2) m → study (0, −0.3, 1.2 − 0.75); the point 1.3 m ahead along ROS x = study y.
  EXPECT_TRUE(t.gaze[0].origin.isApprox(Eigen::Vector3d(0, -0.3, 0.45), 1e-12));
  EXPECT_TRUE(t.gaze[0].direction.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  // ROS −y (right) = study +x.
  EXPECT_TRUE(t.gaze[4].direction.isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  // The separate trigger stream (ms + 1000 s offset): pressed from 0.12 s to 0.18 s, held between samples.
  const std::vector<bool> expected = {false, false, false, true, false};  // frames at 0, .05, .1, .15, .2 s
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(t.hand(Hand::kRight, i).trigger, expected[i]) << i;
  ASSERT_EQ(imported.labels.size(), 2u);
  EXPECT_EQ(imported.labels[1].target, "tray");
  EXPECT_THAT(imported.summary.notes, ::testing::Contains(HasSubstr("labels: from")));
}

TEST(MappedCsvRosTest, TrialsWithoutTargetsGetNoDefaultSegmentsAndTheStudyLoads) {
  RosLog log("ros-no-targets");
  Replace(log.mapping, R"(, "pick_target": "cup", "place_target": "tray")", "");
  const ImportSummary summary = ImportMappedCsv(log.mapping, log.dir / "study");
  EXPECT_EQ(summary.segments, 0u);  // the trigger is pressed, but there is no target to label
  const study::LoadedStudy loaded = study::LoadStudy(log.dir / "study");
  const study::Trial& t = loaded.study.participants.at(0).blocks.at(0).trials.at(0);
  EXPECT_EQ(t.info.pick_target, "");
  EXPECT_EQ(t.info.place_target, "");
  EXPECT_TRUE(loaded.labels.empty());
  EXPECT_TRUE(study::DefaultLabels(loaded.study).empty());
}

TEST(MappedCsvRosTest, DuplicateTimesAreDroppedAndReported) {
  RosLog log("ros-dup");
  std::string tf = ReadText(log.dir / "tf.csv");
  tf += "1000200000000,-0.3,0,1.2,0,0,0,1,0.3,0,0.1,0,0,0,1,1,0.45,0,0.06,0,0,0,1\n";
  WriteText(log.dir / "tf.csv", tf);
  const ImportedStudy imported = ReadMappedCsv(log.mapping);
  bool found = false;
  for (const StreamSummary& s : imported.summary.streams) {
    if (s.stream != "head") continue;
    found = true;
    EXPECT_EQ(s.rows, 4u);
    EXPECT_EQ(s.used, 3u);
    ASSERT_EQ(s.dropped.size(), 1u);
    EXPECT_EQ(s.dropped[0].reason, "duplicate time");
    EXPECT_EQ(s.dropped[0].first_line, 5u);
  }
  EXPECT_TRUE(found);
}

// ------------------------------------------------------------------ bad input

// The InputError a ReadMappedCsv call throws (fails the test if none).
InputError ErrorOf(const fs::path& mapping) {
  try {
    ReadMappedCsv(mapping);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, 0, "", "");
}

TEST(MappedCsvErrorTest, MissingColumn) {
  RosLog log("err-column");
  Replace(log.dir / "tf.csv", "hand_qw,grip", "hand_qw,gripper");
  const InputError e = ErrorOf(log.mapping);
  EXPECT_EQ(e.file(), (log.dir / "tf.csv").string());
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.field(), "grip");
  EXPECT_THAT(e.what(), HasSubstr("missing column 'grip' (the mapping's streams.right_hand.trigger names it"));
}

TEST(MappedCsvErrorTest, UnknownUnit) {
  RosLog log("err-unit");
  Replace(log.mapping, R"("length_unit": "m")", R"("length_unit": "inch")");
  const InputError e = ErrorOf(log.mapping);
  EXPECT_EQ(e.file(), log.mapping.string());
  EXPECT_EQ(e.line(), 2u);
  EXPECT_GT(e.column(), 0u);
  EXPECT_EQ(e.field(), "defaults.length_unit");
  EXPECT_THAT(e.what(), HasSubstr("unknown length unit 'inch' (expected m, cm or mm)"));
}

TEST(MappedCsvErrorTest, UnknownTimeUnitAxesAndEulerOrder) {
  for (const auto& [from, to, field] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {R"("time_unit": "ns")", R"("time_unit": "fortnights")", "defaults.time_unit"},
           {R"("axes": "ros")", R"("axes": "blender")", "defaults.axes"},
           {R"("frame": "head")", R"("frame": "eye")", "streams.gaze.frame"},
           {R"("quaternion_order": "xyzw")", R"("quaternion_order": "zyxw")", "defaults.quaternion_order"}}) {
    RosLog log("err-units");
    Replace(log.mapping, from, to);
    const InputError e = ErrorOf(log.mapping);
    EXPECT_EQ(e.field(), field);
    EXPECT_GT(e.line(), 0u);
  }
}

TEST(MappedCsvErrorTest, NonUnitQuaternion) {
  RosLog log("err-quat");
  // Line 3: the hand's qw 1 → 1.01 (norm 1.01).
  Replace(log.dir / "tf.csv", "0.2,-0.1,0.1,0,0,0,1,1", "0.2,-0.1,0.1,0,0,0,1.01,1");
  const InputError e = ErrorOf(log.mapping);
  EXPECT_EQ(e.file(), (log.dir / "tf.csv").string());
  EXPECT_EQ(e.line(), 3u);
  EXPECT_EQ(e.column(), 12u);  // hand_qx, the first quaternion cell
  EXPECT_EQ(e.field(), "hand_qx");
  EXPECT_THAT(e.what(), HasSubstr("has norm 1.01, not 1 within 0.001"));
  // Within the tolerance it is normalized.
  Replace(log.dir / "tf.csv", "0,0,0,1.01,1", "0,0,0,1.0005,1");
  EXPECT_NO_THROW(ReadMappedCsv(log.mapping));
}

TEST(MappedCsvErrorTest, TimeGoingBackwards) {
  RosLog log("err-time");
  Replace(log.dir / "gaze.csv", "1000200000000,0,0,0,0", "1000050000000,0,0,0,0");
  const InputError e = ErrorOf(log.mapping);
  EXPECT_EQ(e.file(), (log.dir / "gaze.csv").string());
  EXPECT_EQ(e.line(), 4u);
  EXPECT_EQ(e.column(), 1u);
  EXPECT_EQ(e.field(), "stamp");
  EXPECT_THAT(e.what(), HasSubstr("time goes backwards: 1000.05 s after 1000.1 s at line 3"));
}

TEST(MappedCsvErrorTest, GazeOutsideEveryPoseTimeRange) {
  RosLog log("err-gaze-time");
  // The gaze written in µs by mistake: 1000 times smaller.
  Replace(log.mapping, R"("gaze": {"file": "gaze.csv",)", R"("gaze": {"file": "gaze.csv", "time_unit": "us",)");
  const InputError e = ErrorOf(log.mapping);
  EXPECT_EQ(e.file(), (log.dir / "gaze.csv").string());
  EXPECT_EQ(e.line(), 2u);
  EXPECT_EQ(e.field(), "stamp");
  EXPECT_THAT(e.what(), HasSubstr("is outside every pose stream's time range"));
  EXPECT_THAT(e.what(), HasSubstr("check the streams' time_unit and time_offset"));
}

TEST(MappedCsvErrorTest, NonNumericCellUnknownObjectAndUnknownField) {
  {
    RosLog log("err-cell");
    Replace(log.dir / "tf.csv", "0.3,0,0.1,0,0,0,1,1", "0.3,abc,0.1,0,0,0,1,1");
    const InputError e = ErrorOf(log.mapping);
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "hand_y");
    EXPECT_THAT(e.what(), HasSubstr("expected a number, got 'abc'"));
  }
  {
    RosLog log("err-object");
    Replace(log.mapping, R"("objects": {"cup":)", R"("objects": {"mug":)");
    const InputError e = ErrorOf(log.mapping);
    EXPECT_EQ(e.field(), "streams.objects.mug");
    EXPECT_THAT(e.what(), HasSubstr("'mug' is not an object of the scene"));
  }
  {
    RosLog log("err-field");
    Replace(log.mapping, R"("time_unit": "ns")", R"("time_units": "ns")");
    const InputError e = ErrorOf(log.mapping);
    EXPECT_EQ(e.field(), "defaults.time_units");
    EXPECT_THAT(e.what(), HasSubstr("unknown field 'time_units'"));
  }
}

// ------------------------------------------------------------------ atomic writing

TEST(ImportWriteTest, FailedAndCancelledImportsLeaveNothing) {
  RosLog log("write");
  const fs::path out = log.dir / "out" / "study";
  // A failure while reading: nothing written.
  Replace(log.dir / "tf.csv", "0.3,0,0.1,0,0,0,1,1", "0.3,abc,0.1,0,0,0,1,1");
  EXPECT_THROW(ImportMappedCsv(log.mapping, out), InputError);
  EXPECT_FALSE(fs::exists(out));
  Replace(log.dir / "tf.csv", "0.3,abc,0.1", "0.3,0,0.1");
  // Cancelled before it starts.
  std::atomic<bool> cancel{true};
  EXPECT_TRUE(ImportMappedCsv(log.mapping, out, {}, {}, {}, &cancel).cancelled);
  EXPECT_FALSE(fs::exists(out));
  // Cancelled while writing (the progress callback turns the flag on).
  cancel = false;
  const ImportSummary s = ImportMappedCsv(
      log.mapping, out, {}, {},
      [&](std::size_t, std::size_t, std::string_view stage) {
        if (stage == "writing") cancel = true;
      },
      &cancel);
  EXPECT_TRUE(s.cancelled);
  EXPECT_FALSE(fs::exists(out));
  if (fs::exists(out.parent_path()))
    for (const auto& e : fs::directory_iterator(out.parent_path())) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(ImportWriteTest, ExistingStudyIsReplacedOnlyWhenAskedAndSourcesAreProtected) {
  RosLog log("replace");
  const fs::path out = log.dir / "study";
  ImportMappedCsv(log.mapping, out);
  EXPECT_TRUE(fs::exists(out / "study.json"));
  try {
    ImportMappedCsv(log.mapping, out);
    ADD_FAILURE() << "an existing study was replaced without overwrite";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("exists"));
  }
  WriteOptions overwrite;
  overwrite.overwrite = true;
  WriteText(out / "labels" / "mine.csv", "of the old study");
  EXPECT_FALSE(ImportMappedCsv(log.mapping, out, {}, overwrite).cancelled);
  EXPECT_TRUE(study::LoadStudy(out).study.TrialCount() == 1);
  EXPECT_TRUE(fs::exists(out / kImportRecordFileName));
  EXPECT_FALSE(fs::exists(out / "labels" / "mine.csv")) << "the replaced study's files are not carried over";
  for (const auto& e : fs::directory_iterator(log.dir))
    EXPECT_EQ(e.path().filename().string().find("study."), std::string::npos) << "left behind: " << e.path();
  // A folder that is not a study is never replaced; nor one holding a source.
  WriteText(log.dir / "other" / "notes.txt", "mine");
  EXPECT_THROW(ImportMappedCsv(log.mapping, log.dir / "other", {}, overwrite), InputError);
  EXPECT_TRUE(fs::exists(log.dir / "other" / "notes.txt"));
  try {
    ImportMappedCsv(log.mapping, log.dir, {}, overwrite);
    ADD_FAILURE() << "wrote over the source";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("over the source file"));
  }
  EXPECT_TRUE(fs::exists(log.dir / "tf.csv"));
}

}  // namespace
}  // namespace intentscope::importers
