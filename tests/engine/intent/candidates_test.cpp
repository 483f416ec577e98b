#include "engine/intent/candidates.h"

#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::intent {
namespace {

using study::Phase;

class CandidatesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = scene::LoadScene(testing::ResourceDir() / "scenes" / "pick-place-12.json");
    columns_ = {"gs"};
    for (const auto& o : scene_.objects())
      if (o.kind != scene::ObjectKind::kOccluder) columns_.push_back("aoi_" + o.id);
    for (const auto& o : scene_.objects())
      if (o.kind != scene::ObjectKind::kOccluder && o.id != "hand_right") columns_.push_back("tpa_" + o.id);
  }
  // A row where column "aoi_<id>" holds v and everything else 0.
  Eigen::RowVectorXd Row(const std::vector<std::pair<std::string, double>>& values) const {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(columns_.size()));
    for (const auto& [name, v] : values)
      for (std::size_t i = 0; i < columns_.size(); ++i)
        if (columns_[i] == name) row[static_cast<Eigen::Index>(i)] = v;
    return row;
  }
  scene::Scene scene_;
  std::vector<std::string> columns_;
};

TEST_F(CandidatesTest, PickThenPlaceThenTheOtherHand) {
  const auto layout = CandidateLayout::Create(scene_, Hand::kRight, columns_, true);
  ASSERT_EQ(layout.candidates().size(), 13u);
  EXPECT_EQ(layout.pick_count(), 6);
  EXPECT_EQ(layout.candidates()[0].id, "a0");
  EXPECT_EQ(layout.candidates()[6].id, "b0");
  EXPECT_EQ(layout.candidates()[12].id, "hand_left");
  EXPECT_EQ(layout.candidates()[12].phase, Phase::kPlace);
  EXPECT_EQ(*layout.Find("b3", Phase::kPlace), 9);
  EXPECT_FALSE(layout.Find("b3", Phase::kPick).has_value());
  EXPECT_EQ(CandidateLayout::Create(scene_, Hand::kRight, columns_, false).candidates().size(), 12u);
  EXPECT_THROW(CandidateLayout::Create(scene_, Hand::kRight, {"aoi_a0"}, true), std::invalid_argument);
}

TEST_F(CandidatesTest, RearrangementFollowsSpecSection6) {
  const auto layout = CandidateLayout::Create(scene_, Hand::kRight, columns_, true);
  const Eigen::RowVectorXd row = Row({{"gs", 1.0},
                                      {"aoi_a2", 0.5},
                                      {"aoi_a3", 0.2},
                                      {"aoi_b4", 0.1},
                                      {"aoi_hand_left", 0.05},
                                      {"aoi_hand_right", 0.15},
                                      {"tpa_a2", 0.6},
                                      {"tpa_a0", 0.1},
                                      {"tpa_b4", 0.2},
                                      {"tpa_hand_left", 0.1}});
  const FrameSums sums = ComputeFrameSums(layout, row);
  const auto pick_a2 = Rearrange(layout, *layout.Find("a2", Phase::kPick), row, sums);
  Eigen::Matrix<double, 8, 1> expected;
  // gs, AOI(c), Σ other pick AOIs, Σ place AOIs (incl. the other hand), own gripper, TPA(c), Σ other pick TPA, Σ place
  // TPA
  expected << 1.0, 0.5, 0.2, 0.1 + 0.05, 0.15, 0.6, 0.1, 0.2 + 0.1;
  EXPECT_TRUE(pick_a2.isApprox(expected, 1e-12)) << pick_a2.transpose();

  const auto place_b4 = Rearrange(layout, *layout.Find("b4", Phase::kPlace), row, sums);
  expected << 1.0, 0.1, 0.05, 0.5 + 0.2, 0.15, 0.2, 0.1, 0.6 + 0.1;
  EXPECT_TRUE(place_b4.isApprox(expected, 1e-12)) << place_b4.transpose();
}

TEST_F(CandidatesTest, AblationSubsetsKeepTheDocumentedDims) {
  EXPECT_EQ(Dims(FeatureSet::kAll), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(Dims(FeatureSet::kAoiGs), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(Dims(FeatureSet::kTpaGs), (std::vector<int>{0, 5, 6, 7}));
  EXPECT_EQ(Dims(FeatureSet::kAoiTpa), (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
  for (FeatureSet s : kAllFeatureSets) EXPECT_EQ(ParseFeatureSet(ToString(s)), s);
  EXPECT_FALSE(ParseFeatureSet("gaze").has_value());
}

}  // namespace
}  // namespace intentscope::intent
