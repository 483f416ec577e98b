#include "engine/intent/feature_set.h"

namespace intentscope::intent {

std::string_view ToString(FeatureSet set) {
  switch (set) {
    case FeatureSet::kAll:
      return "all";
    case FeatureSet::kAoiGs:
      return "aoi+gs";
    case FeatureSet::kTpaGs:
      return "tpa+gs";
    case FeatureSet::kAoiTpa:
      return "aoi+tpa";
  }
  return "all";
}

std::optional<FeatureSet> ParseFeatureSet(std::string_view text) {
  for (FeatureSet s : kAllFeatureSets)
    if (ToString(s) == text) return s;
  return std::nullopt;
}

const std::vector<int>& Dims(FeatureSet set) {
  static const std::vector<int> all = {0, 1, 2, 3, 4, 5, 6, 7};
  static const std::vector<int> aoi_gs = {0, 1, 2, 3, 4};
  static const std::vector<int> tpa_gs = {0, 5, 6, 7};
  static const std::vector<int> aoi_tpa = {1, 2, 3, 4, 5, 6, 7};
  switch (set) {
    case FeatureSet::kAll:
      return all;
    case FeatureSet::kAoiGs:
      return aoi_gs;
    case FeatureSet::kTpaGs:
      return tpa_gs;
    case FeatureSet::kAoiTpa:
      return aoi_tpa;
  }
  return all;
}

bool UsesAoi(FeatureSet set) { return set != FeatureSet::kTpaGs; }
bool UsesTpa(FeatureSet set) { return set != FeatureSet::kAoiGs; }

}  // namespace intentscope::intent
