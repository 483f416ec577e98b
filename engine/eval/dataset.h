#pragma once

// What the evaluation works on: a study, its labels, and every trial's raw
// feature table for both hands (frames × columns, docs/FORMAT.md "Feature
// CSV"), plus the bookkeeping that maps a labeled segment to frames.

#include <array>
#include <filesystem>
#include <optional>
#include <atomic>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "engine/features/feature_cache.h"
#include "engine/features/study_features.h"
#include "engine/study/labels.h"
#include "engine/study/study.h"

namespace intentscope::eval {

struct TrialFeatures {
  const study::Trial* trial = nullptr;
  /// Indexed by Index(Hand): frames × columns, or 0 rows for a hand
  /// FeatureHands::kLabeled left out (HasFeatures).
  std::array<Eigen::MatrixXd, 2> features;
  bool HasFeatures(Hand hand) const { return features[Index(hand)].rows() > 0; }
};

/// Whose features BuildEvaluationData computes.
enum class FeatureHands {
  kBoth,  ///< both hands of every trial (prediction, display)
  /// The hands a labeled segment of the trial belongs to, and both hands of
  /// hand-over trials: all that training and evaluation read. A single-hand
  /// trial's idle hand would cost a quarter of the study's TPA for nothing.
  kLabeled,
};

/// A labeled segment resolved to its trial and frames [first, end).
struct SegmentFrames {
  const study::Segment* segment = nullptr;
  int trial = -1;  ///< index into EvaluationData::trials
  int first = 0;
  int end = 0;
};

struct EvaluationData {
  EvaluationData() = default;
  EvaluationData(EvaluationData&&) = default;
  EvaluationData& operator=(EvaluationData&&) = default;
  EvaluationData(const EvaluationData&) = delete;  // `segments` points into `labels`

  const study::Study* study = nullptr;
  std::vector<std::string> columns;
  std::vector<TrialFeatures> trials;  ///< one per trial, study order
  study::Labels labels;
  std::vector<SegmentFrames> segments;                           ///< one per label that has ≥ 1 frame
  gaze::AoiShapes aoi_shapes = gaze::AoiShapes::kBoundingBoxes;  ///< the features' AOI geometry

  /// Fills `segments` from `labels` (frames with start ≤ time < end).
  /// `segments` points into `labels`: move an EvaluationData, never copy it.
  void ResolveSegments();
};

/// Computes the feature tables of every trial (`hands`; in parallel, with
/// progress (trials done, total) and cancel) and resolves the segments.
/// Returns nullopt when cancelled. `study` must outlive the result.
std::optional<EvaluationData> BuildEvaluationData(const study::Study& study, study::Labels labels,
                                                  const features::StudyFeaturesOptions& options = {},
                                                  const features::ProgressCallback& progress = {},
                                                  const std::atomic<bool>* cancel = nullptr,
                                                  FeatureHands hands = FeatureHands::kBoth);

/// The evaluation data from precomputed tables of both hands of every trial
/// (features::LoadOrComputeStudyFeatures, the feature cache): the same data
/// BuildEvaluationData computes, without the feature pass. `tables` must be
/// of `study` (same trials in study order).
EvaluationData EvaluationDataFromTables(const study::Study& study, study::Labels labels,
                                        const features::StudyFeatureTables& tables, gaze::AoiShapes shapes);

/// BuildEvaluationData through the feature cache: the tables of both hands
/// of every trial, read from `cacheDir` or computed and written there
/// (features::LoadOrComputeStudyFeatures; an empty `cacheDir` computes
/// without caching). nullopt when cancelled. `outcome` may be null.
std::optional<EvaluationData> CachedEvaluationData(const study::Study& study, study::Labels labels,
                                                   const features::StudyFeaturesOptions& options,
                                                   const std::filesystem::path& cacheDir,
                                                   const features::ProgressCallback& progress = {},
                                                   const std::atomic<bool>* cancel = nullptr,
                                                   features::CacheOutcome* outcome = nullptr);

}  // namespace intentscope::eval
