// TPA on the simulated study (issue 5): at the last frame before the trigger
// press the true pick target has the highest TPA in >= 90 % of pick
// segments, and the true target's TPA rises on average over the last 0.5 s.
// Runs on the whole simulated study (the demo's: 10 participants, 1440 pick
// segments; only the frames up to each press, ≈ 3 s).
//
// With INTENTSCOPE_TPA_CSV=<file> set, the TPA of every target over the
// first right-hand trial's pick and place segments is also written there as
// CSV (docs/figures/tpa_trial.csv; docs/figures/tpa_figure.py draws the figure).

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "engine/motion/tpa_extractor.h"
#include "engine/sim/simulate.h"
#include "engine/study/labels.h"

namespace intentscope::motion {
namespace {

struct SegmentResult {
  std::string trial;
  std::string target;
  Hand hand = Hand::kRight;
  std::string best;          ///< argmax TPA at the last frame before the press
  double last = 0.0;         ///< TPA(target) there
  double earlier = 0.0;      ///< TPA(target) 0.5 s earlier
  std::string best_earlier;  ///< argmax TPA 0.5 s earlier (reported, not asserted)
};

const study::Study& SimulatedStudy() {
  static const study::Study study = [] {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene();  // and the demo's participants and seed
    return sim::SimulateStudy(options);
  }();
  return study;
}

// Runs one hand's extractor over a trial from its first frame to `end_frame`
// (exclusive); `held` says from which frame on the hand holds which object.
// Calls `visit(frame, tpa)` after every frame.
template <typename Visit>
void RunTrial(TpaExtractor& tpa, const study::Trial& trial, std::size_t end_frame, std::optional<std::size_t> held_from,
              std::optional<std::size_t> held_object, Visit&& visit) {
  tpa.Reset(trial.object_ids);
  const std::size_t columns = trial.object_ids.size();
  for (std::size_t f = 0; f < end_frame; ++f) {
    const study::HandSample& own = trial.hand(tpa.hand(), f);
    const study::HandSample& other = trial.hand(Other(tpa.hand()), f);
    TpaFrame frame;
    frame.time = trial.time[f];
    frame.hand_position = own.pose.position;
    frame.hand_valid = own.valid;
    frame.object_poses = std::span<const scene::Pose>(trial.object_poses.data() + f * columns, columns);
    frame.other_hand_position = other.pose.position;
    frame.other_hand_valid = other.valid;
    if (held_from && f >= *held_from) frame.held_object = held_object;
    visit(f, tpa.Update(frame));
  }
}

std::size_t FirstFrameAtOrAfter(const study::Trial& trial, double t) {
  return static_cast<std::size_t>(std::lower_bound(trial.time.begin(), trial.time.end(), t) - trial.time.begin());
}

TEST(TpaStudyTest, TruePickTargetLeadsAtThePressAndRisesOverTheLastHalfSecond) {
  const study::Study& study = SimulatedStudy();
  const scene::Scene& scene = study.scene;
  std::map<Hand, TpaExtractor> extractors;
  for (Hand h : kBothHands) extractors.emplace(h, TpaExtractor(scene, h));

  std::map<std::string, const study::Trial*> trials;
  for (const study::Participant& p : study.participants)
    for (const study::Block& b : p.blocks)
      for (const study::Trial& t : b.trials) trials[t.info.id] = &t;

  std::vector<SegmentResult> results;
  for (const study::Segment& segment : study::DefaultLabels(study)) {
    if (segment.phase != study::Phase::kPick) continue;
    const study::Trial& trial = *trials.at(segment.trial);
    // The last frame strictly before the press.
    const std::size_t press = FirstFrameAtOrAfter(trial, segment.end);
    ASSERT_GT(press, 0u);
    const std::size_t last = press - 1;
    const std::size_t earlier = FirstFrameAtOrAfter(trial, trial.time[last] - 0.5);
    TpaExtractor& tpa = extractors.at(segment.hand);
    const std::size_t target = *tpa.TargetOf(*scene.IndexOf(segment.target));
    SegmentResult r{segment.trial, segment.target, segment.hand, "", 0.0, 0.0, ""};
    RunTrial(tpa, trial, press, std::nullopt, std::nullopt, [&](std::size_t f, std::span<const double> v) {
      if (f == earlier) {
        r.earlier = v[target];
        r.best_earlier = tpa.target_ids()[static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin())];
      }
      if (f == last) {
        r.last = v[target];
        r.best = tpa.target_ids()[static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin())];
      }
    });
    results.push_back(r);
  }
  ASSERT_EQ(results.size(), 1440u);

  std::size_t correct = 0, correct_earlier = 0;
  double rise = 0.0;
  std::map<std::string, int> confusions;
  for (const SegmentResult& r : results) {
    if (r.best == r.target) {
      ++correct;
    } else {
      ++confusions[r.target + "->" + r.best];
    }
    if (r.best_earlier == r.target) ++correct_earlier;
    rise += r.last - r.earlier;
  }
  const double accuracy = static_cast<double>(correct) / static_cast<double>(results.size());
  rise /= static_cast<double>(results.size());
  std::string confusion_text;
  for (const auto& [k, n] : confusions) confusion_text += fmt::format(" {}:{}", k, n);
  RecordProperty("accuracy", fmt::format("{:.4f}", accuracy));
  std::cout << fmt::format(
      "[ TPA      ] {} pick segments, top-1 at the press {:.1f} % (0.5 s before: {:.1f} %), "
      "mean rise of the target's TPA over the last 0.5 s {:+.3f}\n[ TPA      ] misses at the press:{}\n",
      results.size(), 100.0 * accuracy,
      100.0 * static_cast<double>(correct_earlier) / static_cast<double>(results.size()), rise, confusion_text);
  EXPECT_GE(accuracy, 0.90);
  EXPECT_GT(rise, 0.0);
}

TEST(TpaStudyTest, WritesOneTrialsTpaAsCsvOnRequest) {
  const char* path = std::getenv("INTENTSCOPE_TPA_CSV");
  if (path == nullptr) GTEST_SKIP() << "set INTENTSCOPE_TPA_CSV=<file> to write the figure's data";
  const study::Study& study = SimulatedStudy();
  const scene::Scene& scene = study.scene;
  const study::Trial& trial = study.participants.front().blocks.front().trials.front();
  const study::Labels labels = study::DefaultLabels(trial);
  const study::Segment* pick = nullptr;
  const study::Segment* place = nullptr;
  for (const study::Segment& s : labels) (s.phase == study::Phase::kPick ? pick : place) = &s;
  ASSERT_TRUE(pick != nullptr && place != nullptr);
  TpaExtractor tpa(scene, pick->hand);
  std::ofstream out(path);
  out << "# trial " << trial.info.id << ", hand " << ToString(pick->hand) << ", pick " << pick->target << " until "
      << pick->end << " s, place " << place->target << " until " << place->end << " s\n";
  out << "time";
  for (const std::string& id : tpa.target_ids()) out << ',' << id;
  out << '\n';
  const std::size_t end = FirstFrameAtOrAfter(trial, place->end);
  RunTrial(tpa, trial, end, FirstFrameAtOrAfter(trial, pick->end), scene.IndexOf(pick->target),
           [&](std::size_t f, std::span<const double> v) {
             out << fmt::format("{:.4f}", trial.time[f]);
             for (double x : v) out << fmt::format(",{:.5f}", x);
             out << '\n';
           });
  EXPECT_TRUE(out.good());
}

}  // namespace
}  // namespace intentscope::motion
