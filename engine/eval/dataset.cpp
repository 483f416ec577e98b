#include "engine/eval/dataset.h"

#include <algorithm>
#include <stdexcept>

namespace intentscope::eval {
namespace {

constexpr double kTimeTolerance = 1e-6;  // s

}  // namespace

void EvaluationData::ResolveSegments() {
  std::unordered_map<std::string, int> index;
  for (std::size_t i = 0; i < trials.size(); ++i) index[trials[i].trial->info.id] = static_cast<int>(i);
  segments.clear();
  for (const study::Segment& s : labels) {
    auto it = index.find(s.trial);
    if (it == index.end()) continue;
    const std::vector<double>& time = trials[static_cast<std::size_t>(it->second)].trial->time;
    // Label times are written with 1 µs resolution (docs/FORMAT.md): a label
    // boundary within 1 µs of a frame time means that frame.
    const auto first = std::lower_bound(time.begin(), time.end(), s.start - kTimeTolerance) - time.begin();
    const auto end = std::lower_bound(time.begin(), time.end(), s.end - kTimeTolerance) - time.begin();
    if (end <= first) continue;
    segments.push_back({&s, it->second, static_cast<int>(first), static_cast<int>(end)});
  }
}

std::optional<EvaluationData> BuildEvaluationData(const study::Study& study, study::Labels labels,
                                                  const features::StudyFeaturesOptions& options,
                                                  const features::ProgressCallback& progress,
                                                  const std::atomic<bool>* cancel, FeatureHands hands) {
  EvaluationData data;
  data.study = &study;
  data.aoi_shapes = options.features.aoi.shapes;
  data.labels = std::move(labels);
  const std::vector<const study::Trial*> trials = features::TrialsInOrder(study);
  data.trials.resize(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) data.trials[i].trial = trials[i];
  std::unordered_map<std::string, std::array<bool, 2>> labeled;
  for (const study::Segment& s : data.labels) labeled[s.trial][Index(s.hand)] = true;
  const auto needed = [&](const study::Trial& t) -> std::array<bool, 2> {
    if (hands == FeatureHands::kBoth || study::PickingHand(t.info.block) != study::PlacingHand(t.info.block))
      return {true, true};
    const auto it = labeled.find(t.info.id);
    return it == labeled.end() ? std::array<bool, 2>{false, false} : it->second;
  };
  features::StudyFeaturesOptions computing = options;
  computing.tpa_hands = needed;
  features::BothHandsFeatures computed = features::ComputeStudyFeaturesBothHands(study, computing, progress, cancel);
  if (computed.cancelled) return std::nullopt;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (data.columns.empty()) data.columns = computed.tables[i][0].columns;
    const std::array<bool, 2> keep = needed(*trials[i]);
    for (Hand hand : kBothHands) {
      Eigen::MatrixXd& values = data.trials[i].features[Index(hand)];
      values = std::move(computed.tables[i][Index(hand)].values);
      if (!keep[Index(hand)]) values.resize(0, values.cols());
    }
  }
  data.ResolveSegments();
  return std::optional<EvaluationData>(std::move(data));
}

EvaluationData EvaluationDataFromTables(const study::Study& study, study::Labels labels,
                                        const features::StudyFeatureTables& tables, gaze::AoiShapes shapes) {
  EvaluationData data;
  data.study = &study;
  data.aoi_shapes = shapes;
  data.labels = std::move(labels);
  data.columns = tables.columns;
  const std::vector<const study::Trial*> trials = features::TrialsInOrder(study);
  if (trials.size() != tables.values.size())
    throw std::invalid_argument("EvaluationDataFromTables: the feature tables are not of this study");
  data.trials.resize(trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    data.trials[i].trial = trials[i];
    data.trials[i].features = tables.values[i];
  }
  data.ResolveSegments();
  return data;
}

std::optional<EvaluationData> CachedEvaluationData(const study::Study& study, study::Labels labels,
                                                   const features::StudyFeaturesOptions& options,
                                                   const std::filesystem::path& cacheDir,
                                                   const features::ProgressCallback& progress,
                                                   const std::atomic<bool>* cancel, features::CacheOutcome* outcome) {
  const auto tables = features::LoadOrComputeStudyFeatures(study, options, cacheDir, progress, cancel, outcome);
  if (!tables) return std::nullopt;
  return EvaluationDataFromTables(study, std::move(labels), *tables, options.features.aoi.shapes);
}

}  // namespace intentscope::eval
