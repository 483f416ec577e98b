#pragma once

// Feature tables for a whole study, in parallel over trials (ParallelFor, one
// FeatureExtractor per worker). Meant to run off the GUI thread: it reports
// progress and can be cancelled.

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "engine/features/feature_extractor.h"
#include "engine/features/feature_table.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::features {

/// Called after each finished trial with (trials done, total). Calls come
/// from worker threads but never concurrently (a mutex serializes them).
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

struct StudyFeaturesOptions {
  FeatureOptions features;
  unsigned threads = 0;  ///< workers; 0 = DefaultThreadCount()
  /// ComputeStudyFeaturesBothHands: whose TPA a trial needs ([Index(hand)];
  /// the other's TPA columns stay 0). Empty: both hands of every trial.
  std::function<std::array<bool, 2>(const study::Trial&)> tpa_hands;
};

struct StudyFeatures {
  /// One table per trial in study order (participants → blocks → trials);
  /// empty when cancelled — never a partial set.
  std::vector<FeatureTable> tables;
  bool cancelled = false;
};

/// Every trial of `study` for `choice`. `labels` may be null (see
/// FeatureExtractor::Compute); `progress` may be empty; `cancel` may be null —
/// when it becomes true, no further trial is started and the result is
/// {{}, true}. Throws what FeatureExtractor throws (the first error of any
/// trial, after all workers stopped).
StudyFeatures ComputeStudyFeatures(const study::Study& study, HandChoice choice, const study::Labels* labels = nullptr,
                                   const StudyFeaturesOptions& options = {}, const ProgressCallback& progress = {},
                                   const std::atomic<bool>* cancel = nullptr);

/// Both hands' tables of every trial (tables[i][Index(hand)]), the AOI of
/// each frame computed once for both: what the evaluation needs.
struct BothHandsFeatures {
  std::vector<std::array<FeatureTable, 2>> tables;
  bool cancelled = false;
};
BothHandsFeatures ComputeStudyFeaturesBothHands(const study::Study& study, const StudyFeaturesOptions& options = {},
                                                const ProgressCallback& progress = {},
                                                const std::atomic<bool>* cancel = nullptr);

/// The study's trials in study order (what tables[i] refers to).
std::vector<const study::Trial*> TrialsInOrder(const study::Study& study);

}  // namespace intentscope::features
