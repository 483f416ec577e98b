// The simulated study, measured on its raw signals (SPEC §3). The full study
// (10 participants × 4 blocks × 36 trials) is generated once per seed for the
// binary: the tests' seed 7, and the demo's for issue #3's measures.

#include "engine/sim/simulate.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"
#include "engine/sim/demo_study.h"
#include "engine/study/labels.h"
#include "tests/engine/sim/study_measures.h"
#include "tests/support/shared_data.h"

namespace intentscope::sim {
namespace {

using Eigen::Vector3d;
using study::BlockType;
using study::Trial;
using testing::Mean;
using testing::Median;

constexpr double kDeg = M_PI / 180.0;

// The study for a seed, generated once per test binary (~1 s each).
const study::Study& StudyForSeed(std::uint64_t seed) {
  static std::map<std::uint64_t, std::unique_ptr<study::Study>> studies;
  auto& study = studies[seed];
  if (!study) {
    SimulationOptions options;
    options.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
    options.seed = seed;
    study = std::make_unique<study::Study>(SimulateStudy(options));
  }
  return *study;
}

class SimulatedStudyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { study_ = &StudyForSeed(7); }
  template <typename F>
  static void ForEachTrial(F&& f) {
    for (const auto& p : study_->participants)
      for (const auto& b : p.blocks)
        for (const auto& t : b.trials) f(p, b, t);
  }
  static const study::Study* study_;
};
const study::Study* SimulatedStudyTest::study_ = nullptr;

// What issue #3 measures on the raw data, on the tests' seed and on the
// demo's (sim::kDemoSeed).
class SimulatedStudySeedTest : public ::testing::TestWithParam<std::uint64_t> {
 protected:
  const study::Study& study() const { return StudyForSeed(GetParam()); }
};
std::string SeedName(const ::testing::TestParamInfo<std::uint64_t>& seed) {
  return seed.param == kDemoSeed ? std::string("DemoSeed") : "Seed" + std::to_string(seed.param);
}
INSTANTIATE_TEST_SUITE_P(Seeds, SimulatedStudySeedTest, ::testing::Values(std::uint64_t{7}, kDemoSeed), SeedName);

TEST_F(SimulatedStudyTest, HasEveryPairOncePerBlockAt120Hz) {
  const study::Study& s = *study_;
  ASSERT_EQ(s.participants.size(), 10u);
  EXPECT_EQ(s.TrialCount(), 1440u);
  EXPECT_DOUBLE_EQ(s.frame_rate, 120.0);
  std::set<std::string> ids;
  for (const auto& p : s.participants) {
    ASSERT_EQ(p.blocks.size(), 4u);
    std::set<BlockType> types;
    for (const auto& b : p.blocks) {
      types.insert(b.type);
      ASSERT_EQ(b.trials.size(), 36u);
      std::set<std::pair<std::string, std::string>> pairs;
      std::vector<std::string> order;
      for (const Trial& t : b.trials) {
        pairs.emplace(t.info.pick_target, t.info.place_target);
        order.push_back(t.info.pick_target + t.info.place_target);
        EXPECT_TRUE(ids.insert(t.info.id).second) << t.info.id;
        EXPECT_EQ(t.info.participant, p.id);
        EXPECT_EQ(t.info.block, b.type);
        EXPECT_FALSE(t.info.cue_color.empty());
      }
      EXPECT_EQ(pairs.size(), 36u) << "each pick target × each place target";
      EXPECT_FALSE(std::is_sorted(order.begin(), order.end())) << "order is shuffled";
    }
    EXPECT_EQ(types.size(), 4u);
  }
  ForEachTrial([&](const auto&, const auto&, const Trial& t) {
    const std::size_t n = t.FrameCount();
    ASSERT_GT(n, 240u);
    ASSERT_EQ(t.gaze.size(), n);
    ASSERT_EQ(t.head.size(), n);
    ASSERT_EQ(t.hands[0].size(), n);
    ASSERT_EQ(t.hands[1].size(), n);
    ASSERT_EQ(t.object_ids.size(), 6u);
    ASSERT_EQ(t.object_poses.size(), 6 * n);
    EXPECT_EQ(t.time.front(), 0.0);
    for (std::size_t i = 1; i < n; ++i) ASSERT_NEAR(t.time[i] - t.time[i - 1], 1.0 / 120, 1e-12);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(t.gaze[i].origin.allFinite() && t.gaze[i].direction.allFinite());
      ASSERT_NEAR(t.gaze[i].direction.norm(), 1.0, 1e-9);
      ASSERT_NEAR(t.head[i].orientation.norm(), 1.0, 1e-9);
      for (int h = 0; h < 2; ++h) {
        ASSERT_TRUE(t.hands[h][i].pose.position.allFinite());
        ASSERT_NEAR(t.hands[h][i].pose.orientation.norm(), 1.0, 1e-9);
      }
    }
  });
}

TEST_P(SimulatedStudySeedTest, MedianDurationsPerParticipantMatchThePaper) {
  const testing::Durations d = testing::SegmentDurations(study());
  for (const auto& p : study().participants) {
    ASSERT_EQ(d.pick.at(p.id).size(), 144u) << "every trial has a pick segment";
    ASSERT_EQ(d.place.at(p.id).size(), 144u) << "every trial has a place segment";
    EXPECT_THAT(Median(d.pick.at(p.id)), ::testing::AllOf(::testing::Ge(1.1), ::testing::Le(1.5))) << p.id;
    EXPECT_THAT(Median(d.place.at(p.id)), ::testing::AllOf(::testing::Ge(2.2), ::testing::Le(2.6))) << p.id;
  }
}

TEST_F(SimulatedStudyTest, DefaultLabelsFollowTheTriggerEdges) {
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    const study::Labels labels = study::DefaultLabels(t);
    ASSERT_EQ(labels.size(), 2u) << t.info.id;
    EXPECT_EQ(labels[0].hand, study::PickingHand(b.type));
    EXPECT_EQ(labels[1].hand, study::PlacingHand(b.type));
    EXPECT_EQ(labels[0].target, t.info.pick_target);
    EXPECT_EQ(labels[1].target, t.info.place_target);
    EXPECT_LT(labels[1].end, t.time.back()) << "the recording goes on after the release";
    const Hand giver = study::PickingHand(b.type), receiver = study::PlacingHand(b.type);
    if (giver != receiver) {
      // Hand-over: receiver presses while the giver still holds, then the giver lets go.
      std::size_t giver_release = 0;
      for (std::size_t i = 1; i < t.FrameCount(); ++i)
        if (!t.hand(giver, i).trigger && t.hand(giver, i - 1).trigger) giver_release = i;
      ASSERT_GT(giver_release, 0u);
      EXPECT_LT(labels[1].start, t.time[giver_release]);
      EXPECT_GT(labels[1].start, labels[0].end + 0.5) << "carried to the meeting point first";
      EXPECT_GT(t.time[giver_release], labels[1].start + 0.05);
    }
  });
}

// SPEC §3 (issue #17): the gaze consistently fixates the pick target about
// half a second before the press — the start of the last uninterrupted dwell
// within 2° of the target's (visible) shape, per-participant median
// 0.35–0.65 s; the first arrival may be earlier.
TEST_P(SimulatedStudySeedTest, GazeConsistentlyFixatesThePickTargetAboutHalfASecondBeforeThePress) {
  for (const auto& p : study().participants) {
    std::vector<double> consistent;
    int trials = 0;
    for (const auto& b : p.blocks)
      for (const Trial& t : b.trials) {
        ++trials;
        const testing::PickGaze g = testing::MeasurePickGaze(study().scene, t);
        if (!g.consistent_lead) continue;
        consistent.push_back(*g.consistent_lead);
        ASSERT_TRUE(g.first_arrival_lead) << t.info.id;
        EXPECT_GE(*g.first_arrival_lead, *g.consistent_lead) << t.info.id << ": the first arrival is not later";
      }
    EXPECT_GE(consistent.size(), 0.9 * trials) << p.id << ": the dwell should reach the press in most trials";
    EXPECT_THAT(Median(consistent), ::testing::AllOf(::testing::Ge(0.35), ::testing::Le(0.65))) << p.id;
  }
}

// Colour-guided search (SPEC §3, Findlay 1997): the first saccade after cue
// off lands on the target in 50–80 % of a participant's trials. The bounds
// widen by three binomial standard deviations for the participant's trial
// count, and the upper one by 0.05 more: a wrong first fixation can land
// within 2° of the target's visible shape (e.g. on the far-row cylinder
// just behind a near-row target's top; about 6 % of them on the two seeds,
// at most 0.03 of the trials).
TEST_P(SimulatedStudySeedTest, FirstSaccadeGoesToThePickTargetInMostTrials) {
  std::vector<double> shares;
  for (const auto& p : study().participants) {
    int on = 0, measured = 0, trials = 0;
    for (const auto& b : p.blocks)
      for (const Trial& t : b.trials) {
        ++trials;
        if (auto first = testing::MeasurePickGaze(study().scene, t).first_saccade_on_target) {
          ++measured;
          on += *first;
        }
      }
    ASSERT_GE(measured, 0.85 * trials) << p.id << ": a first fixation is found in most trials (blinks hide some)";
    const double n = measured, share = on / n;
    shares.push_back(share);
    EXPECT_GE(share, 0.5 - 3 * std::sqrt(0.5 * 0.5 / n)) << p.id;
    EXPECT_LE(share, 0.8 + 3 * std::sqrt(0.8 * 0.2 / n) + 0.05) << p.id;
  }
  EXPECT_THAT(Mean(shares), ::testing::AllOf(::testing::Ge(0.5), ::testing::Le(0.85)));
}

// Pose of the target object in the frame of the hand holding it.
Eigen::Isometry3d InHand(const Trial& t, std::size_t frame, Hand hand, std::size_t column) {
  return t.hand(hand, frame).pose.ToIsometry().inverse() * t.ObjectPose(frame, column).ToIsometry();
}

TEST_F(SimulatedStudyTest, HeldCylinderFollowsTheHandAndNeverEntersTheTable) {
  const scene::Scene& scene = study_->scene;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    const std::size_t column = *t.ObjectColumn(t.info.pick_target);
    const Hand giver = study::PickingHand(b.type), receiver = study::PlacingHand(b.type);
    const study::Labels labels = study::DefaultLabels(t);
    ASSERT_EQ(labels.size(), 2u);
    auto frame_at = [&](double time) { return static_cast<std::size_t>(std::lround(time * 120.0)); };
    const std::size_t press = frame_at(labels[0].end), receive = frame_at(labels[1].start),
                      release = frame_at(labels[1].end);
    // Held by the giver from its press (to the receiver's press in a hand-over).
    const std::size_t giver_end = giver == receiver ? release : receive;
    const Eigen::Isometry3d grip = InHand(t, press, giver, column);
    for (std::size_t i = press; i < giver_end; ++i)
      ASSERT_TRUE(InHand(t, i, giver, column).isApprox(grip, 1e-9)) << t.info.id << " frame " << i;
    const Eigen::Isometry3d grip2 = InHand(t, receive, receiver, column);
    for (std::size_t i = receive; i < release; ++i)
      ASSERT_TRUE(InHand(t, i, receiver, column).isApprox(grip2, 1e-9)) << t.info.id << " frame " << i;
    // Before the press it stands where the scene puts it; after the release it
    // stands upright on the coaster.
    const Vector3d start = scene.object(*scene.IndexOf(t.info.pick_target)).pose.position;
    for (std::size_t i = 0; i < press; ++i) ASSERT_EQ(t.ObjectPose(i, column).position, start);
    const Vector3d coaster = scene.object(*scene.IndexOf(t.info.place_target)).pose.position;
    const study::Pose& end = t.ObjectPose(t.FrameCount() - 1, column);
    EXPECT_LT((end.position - coaster).head<2>().norm(), 0.03) << t.info.id;
    EXPECT_NEAR(end.position.z(), 0.005 + 0.1, 1e-9);
    EXPECT_GT((end.orientation * Vector3d::UnitZ()).z(), std::cos(1e-6));
    // Lowest point of the (possibly tilted) cylinder stays on or above the table top.
    for (std::size_t i = 0; i < t.FrameCount(); ++i) {
      const study::Pose& pose = t.ObjectPose(i, column);
      const double cz = std::min(1.0, std::abs((pose.orientation * Vector3d::UnitZ()).z()));
      const double lowest = pose.position.z() - 0.1 * cz - 0.05 * std::sqrt(1 - cz * cz);
      ASSERT_GE(lowest, -1e-9) << t.info.id << " frame " << i;
    }
    // Every other cylinder stays put.
    for (std::size_t k = 0; k < t.object_ids.size(); ++k) {
      if (k == column) continue;
      const Vector3d home = scene.object(*scene.IndexOf(t.object_ids[k])).pose.position;
      for (std::size_t i = 0; i < t.FrameCount(); i += 7) ASSERT_EQ(t.ObjectPose(i, k).position, home);
    }
  });
}

TEST_F(SimulatedStudyTest, FarRowIsAboutHalfHiddenFromEachParticipantsEye) {
  const scene::Scene& scene = study_->scene;
  // The far row: pickables with another pickable right in front of them.
  std::vector<std::size_t> far;
  for (std::size_t i : scene.pickables())
    for (std::size_t j : scene.pickables()) {
      const Vector3d d = scene.object(i).pose.position - scene.object(j).pose.position;
      if (d.y() > 0.05 && d.y() < 0.15 && std::abs(d.x()) < 0.1) {
        far.push_back(i);
        break;
      }
    }
  ASSERT_EQ(far.size(), 3u);
  for (const auto& p : study_->participants) {
    // The participant's recorded eye: mean gaze origin over the pick phases.
    Vector3d eye = Vector3d::Zero();
    int n = 0;
    for (const auto& b : p.blocks)
      for (const Trial& t : b.trials)
        for (std::size_t i = 0; i < t.FrameCount() && t.time[i] < 1.0; ++i, ++n) eye += t.gaze[i].origin;
    eye /= n;
    std::vector<double> hidden;
    for (std::size_t k : far) hidden.push_back(testing::HiddenFraction(scene, k, eye));
    EXPECT_THAT(Mean(hidden), ::testing::AllOf(::testing::Ge(0.4), ::testing::Le(0.6))) << p.id;
    for (double h : hidden) EXPECT_THAT(h, ::testing::AllOf(::testing::Ge(0.2), ::testing::Le(0.8))) << p.id;
  }
}

TEST_F(SimulatedStudyTest, TrackerLosesTheGazeInBlinksOfAboutAHundredAndFiftyMilliseconds) {
  std::vector<double> runs;
  std::size_t invalid = 0, total = 0;
  ForEachTrial([&](const auto&, const auto&, const Trial& t) {
    std::size_t run = 0;
    for (std::size_t i = 0; i < t.FrameCount(); ++i) {
      ++total;
      if (!t.gaze[i].valid) {
        ++invalid;
        ++run;
      } else if (run > 0) {
        if (run > 3) runs.push_back(static_cast<double>(run) / 120.0);
        run = 0;
      }
    }
  });
  const double share = static_cast<double>(invalid) / static_cast<double>(total);
  EXPECT_THAT(share, ::testing::AllOf(::testing::Ge(0.01), ::testing::Le(0.12)));
  ASSERT_GT(runs.size(), 500u);
  EXPECT_NEAR(Median(runs), 0.15, 0.03);
}

TEST_F(SimulatedStudyTest, GazeNoiseAndOffsetHaveTrackerMagnitudes) {
  // Sample-to-sample jitter while the true gaze is quiet: the median angle
  // between consecutive valid samples is dominated by tracker noise
  // (0.3° RMS radial per sample → ~0.37° median difference of two samples).
  std::vector<double> steps;
  ForEachTrial([&](const auto& p, const auto&, const Trial& t) {
    if (p.id != "P01" && p.id != "P02") return;
    for (std::size_t i = 1; i < t.FrameCount(); ++i)
      if (t.gaze[i].valid && t.gaze[i - 1].valid)
        steps.push_back(std::acos(std::min(1.0, t.gaze[i].direction.dot(t.gaze[i - 1].direction))) / kDeg);
  });
  EXPECT_THAT(Median(steps), ::testing::AllOf(::testing::Ge(0.25), ::testing::Le(0.6)));
}

TEST_F(SimulatedStudyTest, PlaceGazeMonitorsTheObjectThenLeadsToTheCoaster) {
  // During place: right after the press the eyes are on the held object, the
  // coaster is fixated well before the release, and at the very end the eyes
  // are on the object again (which then covers the coaster).
  const scene::Scene& scene = study_->scene;
  std::vector<double> coaster_leads;
  int monitored = 0, returned = 0, trials = 0;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    if (study::PickingHand(b.type) != study::PlacingHand(b.type)) return;
    ++trials;
    const study::Labels labels = study::DefaultLabels(t);
    const std::size_t column = *t.ObjectColumn(t.info.pick_target);
    const Vector3d coaster = scene.object(*scene.IndexOf(t.info.place_target)).pose.position;
    auto angle_to = [&](std::size_t i, const Vector3d& point) {
      return std::acos(std::min(1.0, t.gaze[i].direction.dot((point - t.gaze[i].origin).normalized()))) / kDeg;
    };
    const auto press = static_cast<std::size_t>(std::lround(labels[1].start * 120));
    const auto release = static_cast<std::size_t>(std::lround(labels[1].end * 120));
    // The gaze ray hits the held cylinder (pose at that frame).
    auto on_object = [&](std::size_t i) {
      const study::Pose& pose = t.ObjectPose(i, column);
      return testing::HitCylinder(t.gaze[i].origin, t.gaze[i].direction, pose.position, 0.05, 0.2).has_value();
    };
    int hits = 0, valid = 0;
    for (std::size_t i = press + 6; i < press + 24; ++i)
      if (t.gaze[i].valid) ++valid, hits += on_object(i);
    monitored += valid > 0 && hits * 2 > valid;
    for (std::size_t i = press; i < release; ++i)
      if (t.gaze[i].valid && angle_to(i, coaster) < 3.0) {
        coaster_leads.push_back(labels[1].end - t.time[i]);
        break;
      }
    hits = valid = 0;
    for (std::size_t i = release - 12; i < release; ++i)
      if (t.gaze[i].valid) ++valid, hits += on_object(i);
    returned += valid > 0 && hits * 2 > valid;
  });
  EXPECT_GT(monitored, 0.8 * trials) << "of " << trials;
  EXPECT_GT(returned, 0.8 * trials) << "of " << trials;
  EXPECT_GT(coaster_leads.size(), 0.95 * trials);
  EXPECT_GT(Median(coaster_leads), 1.0) << "the eyes reach the coaster well before the hand";
}

TEST_F(SimulatedStudyTest, HandoverGazeGoesToTheReceivingHand) {
  int looked = 0, trials = 0;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    const Hand giver = study::PickingHand(b.type), receiver = study::PlacingHand(b.type);
    if (giver == receiver) return;
    ++trials;
    const study::Labels labels = study::DefaultLabels(t);
    for (std::size_t i = static_cast<std::size_t>(std::lround(labels[0].end * 120)); t.time[i] < labels[1].start; ++i) {
      const Vector3d to = (t.hand(receiver, i).pose.position - t.gaze[i].origin).normalized();
      if (t.gaze[i].valid && to.dot(t.gaze[i].direction) > std::cos(3.0 * kDeg)) {
        ++looked;
        break;
      }
    }
  });
  EXPECT_GT(looked, 0.9 * trials);
}

TEST_F(SimulatedStudyTest, ReachIsAmbiguousUntilLateAndEndsAtTheTarget) {
  // Halfway through the pick the hand is still far from the target; at the
  // press it is at the target (centre for side grasps, top for far-row ones).
  const scene::Scene& scene = study_->scene;
  std::vector<double> mid, end;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    const Hand hand = study::PickingHand(b.type);
    const Vector3d target = scene.object(*scene.IndexOf(t.info.pick_target)).pose.position;
    const auto press = static_cast<std::size_t>(std::lround(study::DefaultLabels(t)[0].end * 120));
    mid.push_back((t.hand(hand, press / 2).pose.position - target).head<2>().norm());
    end.push_back((t.hand(hand, press).pose.position - target).head<2>().norm());
  });
  EXPECT_GT(Median(mid), 0.10);
  EXPECT_LT(Median(end), 0.03);
}

// Path length over chord of the pick reach, and pick duration, per hand.
TEST_F(SimulatedStudyTest, LeftHandIsSlowerAndLessStraight) {
  std::map<Hand, std::vector<double>> duration, curvature;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    if (b.type != BlockType::kLeft && b.type != BlockType::kRight) return;
    const Hand hand = study::PickingHand(b.type);
    const auto press = static_cast<std::size_t>(std::lround(study::DefaultLabels(t)[0].end * 120));
    double length = 0;
    for (std::size_t i = 1; i <= press; ++i)
      length += (t.hand(hand, i).pose.position - t.hand(hand, i - 1).pose.position).norm();
    const double chord = (t.hand(hand, press).pose.position - t.hand(hand, 0).pose.position).norm();
    duration[hand].push_back(t.time[press]);
    curvature[hand].push_back(length / chord);
  });
  EXPECT_GT(Median(duration[Hand::kLeft]), Median(duration[Hand::kRight]));
  EXPECT_GT(Mean(curvature[Hand::kLeft]), Mean(curvature[Hand::kRight]));
}

TEST_F(SimulatedStudyTest, IdleHandRestsWithSmallTrackedMotion) {
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    if (b.type != BlockType::kLeft && b.type != BlockType::kRight) return;
    const Hand idle = Other(study::PickingHand(b.type));
    const Vector3d start = t.hand(idle, 0).pose.position;
    double max_distance = 0, moved = 0;
    for (std::size_t i = 0; i < t.FrameCount(); ++i) {
      ASSERT_FALSE(t.hand(idle, i).trigger);
      ASSERT_TRUE(t.hand(idle, i).valid);
      max_distance = std::max(max_distance, (t.hand(idle, i).pose.position - start).norm());
      if (i > 0) moved += (t.hand(idle, i).pose.position - t.hand(idle, i - 1).pose.position).norm();
    }
    EXPECT_LT(max_distance, 0.03) << t.info.id;
    EXPECT_GT(moved, 0.001) << t.info.id << ": a tracked hand is never perfectly still";
  });
}

// The paper's participants never looked at the idle hand in one-handed
// blocks; an idle gripper resting in the line of sight would hide the target
// itself (it once hid the near coasters b2/b5 from the eye, so a gaze-only
// model read "place at the other hand" there).
TEST_F(SimulatedStudyTest, IdleGripperNeverHidesTheTargetFromTheEye) {
  const scene::Scene& scene = study_->scene;
  int checked = 0;
  ForEachTrial([&](const auto&, const auto& b, const Trial& t) {
    if (b.type != BlockType::kLeft && b.type != BlockType::kRight) return;
    const Hand idle = Other(study::PickingHand(b.type));
    const Vector3d half = scene.object(*scene.HandIndex(idle)).shape.HalfExtents();
    for (const study::Segment& s : study::DefaultLabels(t)) {
      const Vector3d target = scene.object(*scene.IndexOf(s.target)).pose.position;
      for (std::size_t i = 0; i < t.FrameCount(); i += 6) {
        if (t.time[i] < s.start || t.time[i] >= s.end) continue;
        ++checked;
        ASSERT_FALSE(testing::SegmentHitsBox(t.gaze[i].origin, target, t.hand(idle, i).pose.ToIsometry(), half))
            << t.info.id << " " << s.target << " at " << t.time[i] << " s";
      }
    }
  });
  EXPECT_GT(checked, 10000);
}

TEST(SimulateOptionsTest, RejectsBadOptionsWithTheFieldNamed) {
  SimulationOptions options;
  options.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
  options.participants = 0;
  try {
    SimulateStudy(options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "participants");
  }
  options.participants = 1;
  options.frame_rate = 0.0;
  EXPECT_THROW(SimulateStudy(options), InputError);
  options.frame_rate = 120.0;
  options.scene = scene::Scene::Create("empty", {});
  try {
    SimulateStudy(options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pickable"));
  }
}

TEST(SimulateOptionsTest, TrialsPerBlockAndFrameRateAreHonoured) {
  SimulationOptions options;
  options.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
  options.participants = 1;
  options.trials_per_block = 40;
  options.frame_rate = 90.0;
  const study::Study s = SimulateStudy(options);
  ASSERT_EQ(s.participants[0].blocks.size(), 4u);
  EXPECT_EQ(s.participants[0].blocks[0].trials.size(), 40u);
  const Trial& t = s.participants[0].blocks[0].trials[0];
  EXPECT_NEAR(t.time[1] - t.time[0], 1.0 / 90.0, 1e-12);
  EXPECT_EQ(study::DefaultLabels(t).size(), 2u);
}

}  // namespace
}  // namespace intentscope::sim
