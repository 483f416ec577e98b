#pragma once

// Features computed once per study (issue 20). Relabeling changes no
// feature, so a retrain after a relabel needs only the HMM fits: a study's
// feature tables are kept in a cache file keyed by everything they depend on
// — the aligned streams of every trial, the scene, the frame rate, the
// feature options and the engine version — under the XDG cache folder. A
// stale key never matches; a corrupt or foreign file is rebuilt, never
// trusted (docs/FORMAT.md "Feature cache").

#include <array>
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "engine/features/study_features.h"

namespace intentscope::features {

/// Both hands' raw feature tables of every trial (study order), TPA of both
/// hands: what ComputeStudyFeaturesBothHands computes without tpa_hands.
struct StudyFeatureTables {
  std::string key;  ///< FeatureCacheKey of the study and options
  std::vector<std::string> columns;
  std::vector<std::string> trial_ids;
  std::vector<std::array<Eigen::MatrixXd, 2>> values;  ///< [trial][Index(hand)]: frames × columns
};

/// 16 hex digits fingerprinting what the tables of `study` under `options` depend on.
std::string FeatureCacheKey(const study::Study& study, const FeatureOptions& options);

/// $XDG_CACHE_HOME/intentscope/features, else ~/.cache/intentscope/features;
/// empty when neither is set (no caching).
std::filesystem::path DefaultFeatureCacheDir();

enum class CacheOutcome {
  kDisabled,  ///< no cache folder: computed
  kHit,       ///< read from the cache file
  kMiss,      ///< no file for the key: computed and written
  kRebuilt,   ///< the file was unreadable, corrupt or not this study's: computed and rewritten
};
/// "cache off", "read from the cache", "computed, cached", "cache was stale or corrupt: computed, cached again".
std::string_view ToString(CacheOutcome outcome);

/// The tables of `study`: read from `cacheDir`/<key>.features if a valid file
/// is there, else computed (options.tpa_hands is ignored: both hands) and,
/// when `cacheDir` is not empty, written atomically. Returns nullptr when
/// `cancel` stopped the computation. A cache that cannot be written is not
/// an error (the tables are returned; `outcome` says kDisabled).
std::shared_ptr<const StudyFeatureTables> LoadOrComputeStudyFeatures(
    const study::Study& study, const StudyFeaturesOptions& options, const std::filesystem::path& cacheDir,
    const ProgressCallback& progress = {}, const std::atomic<bool>* cancel = nullptr, CacheOutcome* outcome = nullptr);

}  // namespace intentscope::features
