#include "engine/features/study_features.h"

#include <memory>
#include <mutex>

#include "engine/common/parallel_for.h"

namespace intentscope::features {

std::vector<const study::Trial*> TrialsInOrder(const study::Study& study) {
  std::vector<const study::Trial*> trials;
  for (const study::Participant& p : study.participants) {
    for (const study::Block& b : p.blocks) {
      for (const study::Trial& t : b.trials) trials.push_back(&t);
    }
  }
  return trials;
}

namespace {

// Runs compute(extractor, trial) → tables[i] over every trial in parallel, with
// progress and cancel; on cancel the result is empty (never partial).
template <typename Table, typename Compute>
bool ForEachTrial(const study::Study& study, const StudyFeaturesOptions& options, const ProgressCallback& progress,
                  const std::atomic<bool>* cancel, std::vector<Table>& tables, Compute&& compute) {
  const std::vector<const study::Trial*> trials = TrialsInOrder(study);
  const unsigned threads = options.threads == 0 ? DefaultThreadCount() : options.threads;
  const std::size_t workers = std::min<std::size_t>(threads, std::max<std::size_t>(trials.size(), 1));
  // Built up front on this thread, so option errors surface before any work.
  std::vector<std::unique_ptr<FeatureExtractor>> extractors;
  for (std::size_t w = 0; w < workers; ++w) {
    extractors.push_back(std::make_unique<FeatureExtractor>(study.scene, study.frame_rate, options.features));
  }
  tables.resize(trials.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::atomic<bool> stopped{false};
  ParallelFor(trials.size(), static_cast<unsigned>(workers), [&](std::size_t i, unsigned worker) {
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
      stopped = true;
      return;
    }
    tables[i] = compute(*extractors[worker], *trials[i]);
    if (progress) {
      std::lock_guard lock(progress_mutex);
      progress(++done, trials.size());
    }
  });
  if (stopped) tables.clear();
  return !stopped;
}

}  // namespace

StudyFeatures ComputeStudyFeatures(const study::Study& study, HandChoice choice, const study::Labels* labels,
                                   const StudyFeaturesOptions& options, const ProgressCallback& progress,
                                   const std::atomic<bool>* cancel) {
  StudyFeatures result;
  result.cancelled =
      !ForEachTrial(study, options, progress, cancel, result.tables,
                    [&](FeatureExtractor& e, const study::Trial& t) { return e.Compute(t, choice, labels); });
  return result;
}

BothHandsFeatures ComputeStudyFeaturesBothHands(const study::Study& study, const StudyFeaturesOptions& options,
                                                const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  BothHandsFeatures result;
  result.cancelled =
      !ForEachTrial(study, options, progress, cancel, result.tables, [&](FeatureExtractor& e, const study::Trial& t) {
        return e.ComputeBothHands(t, options.tpa_hands ? options.tpa_hands(t) : std::array<bool, 2>{true, true});
      });
  return result;
}

}  // namespace intentscope::features
