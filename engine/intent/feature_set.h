#pragma once

// The scene-independent 8-vector of SPEC §6 and its ablation subsets.
//
// For a candidate pick target c (A = pick candidates, P = place candidates):
//   x = [GS, AOI(c), Σ_{a∈A, a≠c} AOI(a), Σ_{b∈P} AOI(b), AOI(own gripper),
//        TPA(c), Σ_{a≠c} TPA(a), Σ_{b∈P} TPA(b)]
// For a candidate place target c the roles of A and P are swapped.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace intentscope::intent {

inline constexpr int kFullDims = 8;

enum class FeatureSet {
  kAll,     ///< dims 0–7
  kAoiGs,   ///< dims 0–4
  kTpaGs,   ///< dims 0, 5, 6, 7
  kAoiTpa,  ///< dims 1–7
};

inline constexpr std::array<FeatureSet, 4> kAllFeatureSets = {FeatureSet::kAll, FeatureSet::kAoiGs, FeatureSet::kTpaGs,
                                                              FeatureSet::kAoiTpa};

/// "all", "aoi+gs", "tpa+gs", "aoi+tpa" — the spelling of the CLI, model
/// files and reports.
std::string_view ToString(FeatureSet set);
std::optional<FeatureSet> ParseFeatureSet(std::string_view text);

/// The indices into the 8-vector that `set` keeps, ascending.
const std::vector<int>& Dims(FeatureSet set);

/// Whether `set` uses any AOI / TPA column (so callers can skip computing it).
bool UsesAoi(FeatureSet set);
bool UsesTpa(FeatureSet set);

}  // namespace intentscope::intent
