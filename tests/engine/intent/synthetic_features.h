#pragma once

// Synthetic raw feature tables with a known answer, for classifier tests that
// must not depend on the simulator: during the pick phase (GS = 0) the gaze
// settles on the pick target after a search period and the TPA of the target
// rises; in the place phase (GS = 1) the same happens for the place target.

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/intent/candidates.h"
#include "engine/intent/training.h"
#include "engine/scene/scene.h"

namespace intentscope::intent::testing {

struct SyntheticTrial {
  Eigen::MatrixXd features;  ///< frames × columns
  int press = 0;             ///< first place frame
  std::string pick, place;
};

inline std::vector<std::string> SyntheticColumns(const scene::Scene& scene) {
  std::vector<std::string> columns = {"gs"};
  for (const auto& o : scene.objects())
    if (o.kind != scene::ObjectKind::kOccluder) columns.push_back("aoi_" + o.id);
  for (const auto& o : scene.objects())
    if (o.kind != scene::ObjectKind::kOccluder && o.id != "hand_right") columns.push_back("tpa_" + o.id);
  return columns;
}

inline SyntheticTrial MakeSyntheticTrial(const scene::Scene& scene, const std::vector<std::string>& columns,
                                         int pick_index, int place_index, std::mt19937_64& rng) {
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<Eigen::Index>(i);
    return static_cast<Eigen::Index>(-1);
  };
  SyntheticTrial trial;
  trial.pick = scene.object(scene.pickables()[static_cast<std::size_t>(pick_index)]).id;
  trial.place = scene.object(scene.placeables()[static_cast<std::size_t>(place_index)]).id;
  const int pick_frames = 130 + static_cast<int>(uniform() * 40);
  const int place_frames = 260 + static_cast<int>(uniform() * 40);
  trial.press = pick_frames;
  const int frames = pick_frames + place_frames;
  trial.features = Eigen::MatrixXd::Zero(frames, static_cast<Eigen::Index>(columns.size()));
  std::vector<std::string> aoi_ids, tpa_ids;
  for (const auto& c : columns) {
    if (c.rfind("aoi_", 0) == 0) aoi_ids.push_back(c.substr(4));
    if (c.rfind("tpa_", 0) == 0) tpa_ids.push_back(c.substr(4));
  }
  std::string glance = aoi_ids[rng() % aoi_ids.size()];
  for (int t = 0; t < frames; ++t) {
    const bool pick = t < pick_frames;
    const int phase_start = pick ? 0 : pick_frames;
    const double progress = static_cast<double>(t - phase_start) / (pick ? pick_frames : place_frames);
    const std::string& target = pick ? trial.pick : trial.place;
    trial.features(t, col("gs")) = pick ? 0.0 : 1.0;
    if (t % 25 == 0) glance = aoi_ids[rng() % aoi_ids.size()];
    const bool on_target = progress > 0.3 && uniform() < 0.9;
    const std::string& looked = on_target ? target : glance;
    trial.features(t, col("aoi_" + looked)) = 0.8 + 0.2 * uniform();
    trial.features(t, col("aoi_" + aoi_ids[rng() % aoi_ids.size()])) += 0.1 * uniform();
    const double sum = trial.features.row(t).segment(1, static_cast<Eigen::Index>(aoi_ids.size())).sum();
    trial.features.row(t).segment(1, static_cast<Eigen::Index>(aoi_ids.size())) /= sum;
    // TPA: the target's share grows with progress, the rest is spread evenly.
    const double share = 0.1 + 0.8 * progress * progress;
    for (const std::string& id : tpa_ids)
      trial.features(t, col("tpa_" + id)) = (1 - share) / static_cast<double>(tpa_ids.size() - 1) * (0.5 + uniform());
    trial.features(t, col("tpa_" + target)) = share;
  }
  return trial;
}

/// Training sequences of `reps` × every (pick, place) pair of synthetic
/// trials for the right hand, each segment rearranged for its target and
/// (background) for a non-target, as eval::RearrangeSegments does.
struct SyntheticSequences {
  PhaseSequences pick, place;
};
inline SyntheticSequences MakeSyntheticSequences(const scene::Scene& scene, const std::vector<std::string>& columns,
                                                 int reps, std::mt19937_64& rng) {
  const auto layout = CandidateLayout::Create(scene, Hand::kRight, columns, true);
  const int picks = layout.pick_count(), candidates = static_cast<int>(layout.candidates().size());
  SyntheticSequences out;
  for (int rep = 0; rep < reps; ++rep)
    for (int a = 0; a < picks; ++a)
      for (int b = 0; b < static_cast<int>(scene.placeables().size()); ++b) {
        const auto trial = MakeSyntheticTrial(scene, columns, a, b, rng);
        const int end = static_cast<int>(trial.features.rows());
        const std::size_t ordinal = out.pick.target.size();
        out.pick.target.push_back(RearrangedSequence(layout, trial.features, 0, trial.press, a, FeatureSet::kAll));
        out.place.target.push_back(
            RearrangedSequence(layout, trial.features, trial.press, end, picks + b, FeatureSet::kAll));
        out.pick.background.push_back(RearrangedSequence(layout, trial.features, 0, trial.press,
                                                         BackgroundCandidate(a, 0, picks, ordinal), FeatureSet::kAll));
        out.place.background.push_back(RearrangedSequence(layout, trial.features, trial.press, end,
                                                          BackgroundCandidate(picks + b, picks, candidates, ordinal),
                                                          FeatureSet::kAll));
      }
  return out;
}

}  // namespace intentscope::intent::testing
