#include "engine/features/feature_table.h"

namespace intentscope::features {

std::string_view ToString(HandChoice choice) {
  switch (choice) {
    case HandChoice::kLeft:
      return "left";
    case HandChoice::kRight:
      return "right";
    case HandChoice::kActing:
      return "acting";
  }
  return "acting";
}

std::optional<HandChoice> ParseHandChoice(std::string_view text) {
  if (text == "left") return HandChoice::kLeft;
  if (text == "right") return HandChoice::kRight;
  if (text == "acting") return HandChoice::kActing;
  return std::nullopt;
}

FeatureColumns::FeatureColumns(const scene::Scene& scene, bool with_tpa) {
  // The AOI order of gaze::AoiRenderer: pickables, placeables, left, right gripper.
  for (std::size_t j : scene.pickables()) aoi_ids_.push_back(scene.object(j).id);
  for (std::size_t j : scene.placeables()) aoi_ids_.push_back(scene.object(j).id);
  for (Hand h : kBothHands) {
    if (auto j = scene.HandIndex(h)) aoi_ids_.push_back(scene.object(*j).id);
  }
  if (with_tpa) tpa_ids_ = aoi_ids_;
  names_ = {"time", "gs"};
  for (const std::string& id : aoi_ids_) names_.push_back("aoi_" + id);
  for (const std::string& id : tpa_ids_) names_.push_back("tpa_" + id);
}

std::optional<int> FeatureColumns::Find(std::string_view name) const {
  for (std::size_t k = 0; k < names_.size(); ++k) {
    if (names_[k] == name) return static_cast<int>(k);
  }
  return std::nullopt;
}

}  // namespace intentscope::features
