// Per-frame Target Path Analysis for one hand in the demo scene (13 targets ×
// 3 approach points): the cost the 120 Hz streaming predictor pays per hand.
// Target (issue 5): median ≤ 30 µs single-threaded. Report the median of the
// repetitions: bench_tpa --benchmark_repetitions=10 (set below by default).

#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/motion/tpa_extractor.h"
#include "engine/scene/scene_json.h"

namespace {

using intentscope::motion::TpaExtractor;
using intentscope::motion::TpaFrame;

// A realistic right-hand trial at 120 Hz: rest, a minimum-jerk reach with a
// lift over the near row to the top of a2 (far row), then a minimum-jerk
// carry to coaster b4, with the held cylinder moving with the hand.
struct Trial {
  std::vector<double> time;
  std::vector<Eigen::Vector3d> hand;
  std::vector<std::vector<intentscope::scene::Pose>> poses;  // per frame, columns a0..a5
};

Eigen::Vector3d MinimumJerk(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  return a + (s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)) * (b - a);
}

Trial MakeTrial(const intentscope::scene::Scene& scene) {
  Trial t;
  const Eigen::Vector3d rest(0.25, 0.05, 0.2);
  const Eigen::Vector3d grasp = scene.object(*scene.IndexOf("a2")).pose.position + Eigen::Vector3d(0, 0, 0.12);
  const Eigen::Vector3d place = scene.object(*scene.IndexOf("b4")).pose.position + Eigen::Vector3d(0, 0, 0.23);
  std::vector<intentscope::scene::Pose> poses;
  for (const char* id : {"a0", "a1", "a2", "a3", "a4", "a5"}) poses.push_back(scene.object(*scene.IndexOf(id)).pose);
  const int rest_frames = 24, reach_frames = 156, carry_frames = 288;
  for (int k = 0; k < rest_frames + reach_frames + carry_frames; ++k) {
    Eigen::Vector3d h = rest;
    if (k >= rest_frames && k < rest_frames + reach_frames) {
      const double s = (k - rest_frames) / static_cast<double>(reach_frames);
      h = MinimumJerk(rest, grasp, s) + Eigen::Vector3d(0, 0, 0.08 * std::sin(M_PI * s));
    } else if (k >= rest_frames + reach_frames) {
      const double s = (k - rest_frames - reach_frames) / static_cast<double>(carry_frames);
      h = MinimumJerk(grasp, place, s) + Eigen::Vector3d(0, 0, 0.06 * std::sin(M_PI * s));
      poses[2].position = h - Eigen::Vector3d(0, 0, 0.12);
    }
    t.time.push_back(k / 120.0);
    t.hand.push_back(h);
    t.poses.push_back(poses);
  }
  return t;
}

void BM_TpaPerFrameOneHand(benchmark::State& state) {
  const auto scene = intentscope::scene::LoadScene(std::filesystem::path(INTENTSCOPE_SOURCE_DIR) /
                                                   "resources/scenes/pick-place-12.json");
  TpaExtractor tpa(scene, intentscope::Hand::kRight);
  const Trial trial = MakeTrial(scene);
  const std::vector<std::string> columns = {"a0", "a1", "a2", "a3", "a4", "a5"};
  const std::size_t a2 = *scene.IndexOf("a2");
  const std::size_t grasp_frame = 24 + 156;
  std::size_t k = 0;
  tpa.Reset(columns);
  for (auto _ : state) {
    if (k == trial.time.size()) {
      state.PauseTiming();
      tpa.Reset(columns);
      k = 0;
      state.ResumeTiming();
    }
    TpaFrame f;
    f.time = trial.time[k];
    f.hand_position = trial.hand[k];
    f.hand_valid = true;
    f.object_poses = trial.poses[k];
    f.other_hand_position = Eigen::Vector3d(-0.25, 0.05, 0.2);
    f.other_hand_valid = true;
    if (k >= grasp_frame) f.held_object = a2;
    benchmark::DoNotOptimize(tpa.Update(f).data());
    ++k;
  }
  state.counters["targets"] = static_cast<double>(tpa.target_count());
}
BENCHMARK(BM_TpaPerFrameOneHand)->Unit(benchmark::kMicrosecond)->Repetitions(10)->ReportAggregatesOnly(true);

}  // namespace
