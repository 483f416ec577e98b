// Same seed → byte-identical saved files (for any thread count); different
// seed → different data; a participant's data do not depend on how many
// participants are simulated.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/sim/simulate.h"
#include "engine/study/labels.h"
#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"

namespace intentscope::sim {
namespace {

namespace fs = std::filesystem;

class DeterminismTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("intentscope-sim-determinism-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static SimulationOptions Options(std::uint64_t seed, unsigned threads, int participants = 2) {
    SimulationOptions o;
    o.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
    o.participants = participants;
    o.trials_per_block = 3;
    o.seed = seed;
    o.threads = threads;
    return o;
  }
  fs::path Save(const SimulationOptions& options, const std::string& name) {
    const study::Study s = SimulateStudy(options);
    const fs::path dir = root_ / name;
    study::SaveStudy(s, study::DefaultLabels(s), dir);
    return dir;
  }
  // Relative path → file contents of every file under dir.
  static std::map<std::string, std::string> Files(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      files[fs::relative(entry.path(), dir).string()] = text.str();
    }
    return files;
  }
  fs::path root_;
};

TEST_F(DeterminismTest, SameSeedGivesByteIdenticalFilesForAnyThreadCount) {
  const auto a = Files(Save(Options(11, 1), "a"));
  const auto b = Files(Save(Options(11, 3), "b"));
  ASSERT_GT(a.size(), 2u * 4u * 3u) << "a manifest, labels and per-trial streams";
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, contents] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(b.at(name) == contents) << name << " differs";
  }
}

TEST_F(DeterminismTest, DifferentSeedGivesDifferentRecordings) {
  const auto a = Files(Save(Options(11, 2), "a"));
  const auto b = Files(Save(Options(12, 2), "b"));
  int differing = 0, streams = 0;
  for (const auto& [name, contents] : a) {
    if (name.find(".csv") == std::string::npos || name == study::kLabelsFileName) continue;
    ++streams;
    differing += !b.count(name) || b.at(name) != contents;
  }
  ASSERT_GT(streams, 0);
  EXPECT_EQ(differing, streams) << "every stream file should change with the seed";
}

TEST(ParticipantIndependenceTest, AParticipantsTrialsDoNotDependOnTheStudySize) {
  SimulationOptions o;
  o.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
  o.trials_per_block = 2;
  o.participants = 1;
  const study::Study one = SimulateStudy(o);
  o.participants = 3;
  const study::Study three = SimulateStudy(o);
  const auto& a = one.participants[0].blocks[2].trials[1];
  const auto& b = three.participants[0].blocks[2].trials[1];
  ASSERT_EQ(a.FrameCount(), b.FrameCount());
  EXPECT_EQ(a.info.id, b.info.id);
  for (std::size_t i = 0; i < a.FrameCount(); ++i) {
    ASSERT_EQ(a.gaze[i].direction, b.gaze[i].direction);
    ASSERT_EQ(a.hands[1][i].pose.position, b.hands[1][i].pose.position);
  }
  EXPECT_NE(three.participants[1].blocks[0].trials[0].gaze[10].direction,
            three.participants[2].blocks[0].trials[0].gaze[10].direction);
}

}  // namespace
}  // namespace intentscope::sim
