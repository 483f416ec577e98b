// The feature cache (issue 20): a second call reads exactly what the first
// computed; a corrupt file, another study or other options never hit; the
// evaluation data built from the cached tables trains the very model the
// uncached path trains.

#include "engine/features/feature_cache.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/scene/scene_json.h"
#include "engine/sim/simulate.h"
#include "tests/support/shared_data.h"

namespace intentscope::features {
namespace {

namespace fs = std::filesystem;

class FeatureCacheTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::SimulationOptions options;
    options.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
    options.participants = 1;
    options.trials_per_block = 2;
    study_ = new study::Study(sim::SimulateStudy(options));
  }
  static void TearDownTestSuite() { delete study_; }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intentscope-feature-cache-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path OnlyFile() const {
    fs::path found;
    for (const auto& e : fs::directory_iterator(dir_)) found = e.path();
    return found;
  }

  static study::Study* study_;
  fs::path dir_;
};

study::Study* FeatureCacheTest::study_ = nullptr;

TEST_F(FeatureCacheTest, ASecondCallReadsExactlyWhatTheFirstComputed) {
  CacheOutcome first = CacheOutcome::kDisabled, second = CacheOutcome::kDisabled;
  const auto computed = LoadOrComputeStudyFeatures(*study_, {}, dir_, {}, nullptr, &first);
  const auto read = LoadOrComputeStudyFeatures(*study_, {}, dir_, {}, nullptr, &second);
  ASSERT_TRUE(computed && read);
  EXPECT_EQ(first, CacheOutcome::kMiss);
  EXPECT_EQ(second, CacheOutcome::kHit);
  EXPECT_EQ(read->columns, computed->columns);
  EXPECT_EQ(read->trial_ids, computed->trial_ids);
  ASSERT_EQ(read->values.size(), study_->TrialCount());
  for (std::size_t i = 0; i < read->values.size(); ++i)
    for (int h = 0; h < 2; ++h) {
      ASSERT_EQ(read->values[i][h].rows(),
                static_cast<Eigen::Index>(study_->participants[0].blocks[i / 2].trials[i % 2].FrameCount()));
      EXPECT_TRUE((read->values[i][h].array() == computed->values[i][h].array()).all()) << "bit for bit";
    }
  // The tables are those of the uncached computation of both hands.
  const BothHandsFeatures direct = ComputeStudyFeaturesBothHands(*study_);
  EXPECT_TRUE((direct.tables[3][1].values.array() == read->values[3][1].array()).all());
}

TEST_F(FeatureCacheTest, ACorruptFileIsRebuiltNeverTrusted) {
  ASSERT_TRUE(LoadOrComputeStudyFeatures(*study_, {}, dir_));
  const fs::path file = OnlyFile();
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    f.put('\x7f');
  }
  CacheOutcome outcome = CacheOutcome::kHit;
  const auto rebuilt = LoadOrComputeStudyFeatures(*study_, {}, dir_, {}, nullptr, &outcome);
  EXPECT_EQ(outcome, CacheOutcome::kRebuilt);
  const auto again = LoadOrComputeStudyFeatures(*study_, {}, dir_, {}, nullptr, &outcome);
  EXPECT_EQ(outcome, CacheOutcome::kHit);
  EXPECT_TRUE((again->values[0][0].array() == rebuilt->values[0][0].array()).all());
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "short";
  LoadOrComputeStudyFeatures(*study_, {}, dir_, {}, nullptr, &outcome);
  EXPECT_EQ(outcome, CacheOutcome::kRebuilt);
}

TEST_F(FeatureCacheTest, AnotherStudyOrOtherOptionsHaveAnotherKey) {
  const std::string key = FeatureCacheKey(*study_, {});
  EXPECT_EQ(key, FeatureCacheKey(*study_, {})) << "deterministic";
  study::Study edited = *study_;
  edited.participants[0].blocks[1].trials[0].gaze[10].direction.x() += 1e-12;
  EXPECT_NE(FeatureCacheKey(edited, {}), key);
  FeatureOptions exact;
  exact.aoi.shapes = gaze::AoiShapes::kExact;
  EXPECT_NE(FeatureCacheKey(*study_, exact), key);
  FeatureOptions tpa;
  tpa.tpa.temperature = 0.06;
  EXPECT_NE(FeatureCacheKey(*study_, tpa), key);
  CacheOutcome outcome = CacheOutcome::kHit;
  ASSERT_TRUE(LoadOrComputeStudyFeatures(*study_, {}, dir_));
  LoadOrComputeStudyFeatures(edited, {}, dir_, {}, nullptr, &outcome);
  EXPECT_EQ(outcome, CacheOutcome::kMiss);
}

TEST_F(FeatureCacheTest, TheCachedDataTrainsTheModelTheUncachedPathTrains) {
  const study::Labels labels = study::DefaultLabels(*study_);
  auto uncached = eval::BuildEvaluationData(*study_, labels, {}, {}, nullptr, eval::FeatureHands::kLabeled);
  auto cached = eval::CachedEvaluationData(*study_, labels, {}, dir_);
  ASSERT_TRUE(uncached && cached);
  ASSERT_EQ(uncached->segments.size(), cached->segments.size());
  intent::TrainingOptions quick;
  quick.fit.n_iter = 3;
  intent::Provenance fixed;
  fixed.created = "2026-12-24T00:00:00Z";
  const auto a = eval::TrainOnSegments(*uncached, quick, {}, fixed);
  const auto b = eval::TrainOnSegments(*cached, quick, {}, fixed);
  EXPECT_TRUE((a.pick.means().array() == b.pick.means().array()).all());
  ASSERT_EQ(a.place.covars().size(), b.place.covars().size());
  for (std::size_t k = 0; k < a.place.covars().size(); ++k)
    EXPECT_TRUE((a.place.covars()[k].array() == b.place.covars()[k].array()).all());
}

}  // namespace
}  // namespace intentscope::features
