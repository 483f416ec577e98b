#include "engine/intent/fixation_baseline.h"

#include <gtest/gtest.h>

#include "engine/scene/scene_json.h"
#include "tests/support/shared_data.h"

namespace intentscope::intent {
namespace {

TEST(FixationBaselineTest, MajorityWinnerOfThePhasesCandidates) {
  const scene::Scene scene = scene::LoadScene(testing::ResourceDir() / "scenes" / "pick-place-12.json");
  const std::vector<std::string> columns = {"gs", "aoi_a0", "aoi_a1", "aoi_b0"};
  const auto layout = CandidateLayout::Create(scene, Hand::kRight, columns, false);
  // 6 frames: a1 wins frames 0–3, a0 frame 4, nothing frame 5; then GS goes to 1 and b0 is looked at.
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(8, 4);
  for (int t = 0; t < 4; ++t) f(t, 2) = 0.9;
  f(4, 1) = 0.8;
  f(6, 0) = f(7, 0) = 1.0;
  f(6, 3) = f(7, 3) = 0.7;
  const std::vector<int> p = FixationBaseline(layout, f, 4);
  const int a1 = *layout.Find("a1", study::Phase::kPick);
  const int b0 = *layout.Find("b0", study::Phase::kPlace);
  EXPECT_EQ(p[0], a1);
  EXPECT_EQ(p[3], a1);
  EXPECT_EQ(p[4], a1) << "3 of 4 window frames";
  EXPECT_EQ(p[5], -1) << "a1 holds 2 of 4 frames: no strict majority";
  EXPECT_EQ(p[6], -1) << "GS = 1: only place candidates vote; b0 has 1 of 4";
  EXPECT_EQ(p[7], -1) << "b0 has 2 of 4";
  const std::vector<int> short_window = FixationBaseline(layout, f, 2);
  EXPECT_EQ(short_window[7], b0);
}

}  // namespace
}  // namespace intentscope::intent
