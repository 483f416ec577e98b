#include "engine/intent/candidates.h"

#include <stdexcept>

namespace intentscope::intent {
namespace {

int ColumnOf(const std::vector<std::string>& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

double At(const Eigen::Ref<const Eigen::RowVectorXd>& row, int column) { return column < 0 ? 0.0 : row[column]; }

}  // namespace

CandidateLayout CandidateLayout::Create(const scene::Scene& scene, Hand hand, const std::vector<std::string>& columns,
                                        bool other_hand_as_place_target) {
  CandidateLayout layout;
  layout.hand_ = hand;
  layout.gs_column_ = ColumnOf(columns, "gs");
  if (layout.gs_column_ < 0) throw std::invalid_argument("feature columns have no 'gs' column");
  auto add = [&](const std::string& id, study::Phase phase) {
    layout.candidates_.push_back({id, phase, ColumnOf(columns, "aoi_" + id), ColumnOf(columns, "tpa_" + id)});
  };
  for (std::size_t i : scene.pickables()) add(scene.object(i).id, study::Phase::kPick);
  layout.pick_count_ = static_cast<int>(layout.candidates_.size());
  for (std::size_t i : scene.placeables()) add(scene.object(i).id, study::Phase::kPlace);
  if (other_hand_as_place_target) {
    if (auto other = scene.HandIndex(Other(hand))) add(scene.object(*other).id, study::Phase::kPlace);
  }
  if (auto own = scene.HandIndex(hand)) layout.own_aoi_column_ = ColumnOf(columns, "aoi_" + scene.object(*own).id);
  return layout;
}

std::optional<int> CandidateLayout::Find(const std::string& id, study::Phase phase) const {
  for (std::size_t i = 0; i < candidates_.size(); ++i)
    if (candidates_[i].id == id && candidates_[i].phase == phase) return static_cast<int>(i);
  return std::nullopt;
}

FrameSums ComputeFrameSums(const CandidateLayout& layout, const Eigen::Ref<const Eigen::RowVectorXd>& row) {
  FrameSums s;
  s.gs = row[layout.gs_column()];
  s.own_aoi = At(row, layout.own_gripper_aoi_column());
  const auto& cands = layout.candidates();
  for (int c = 0; c < static_cast<int>(cands.size()); ++c) {
    const bool pick = c < layout.pick_count();
    (pick ? s.pick_aoi : s.place_aoi) += At(row, cands[c].aoi_column);
    (pick ? s.pick_tpa : s.place_tpa) += At(row, cands[c].tpa_column);
  }
  return s;
}

Eigen::Matrix<double, kFullDims, 1> Rearrange(const CandidateLayout& layout, int c,
                                              const Eigen::Ref<const Eigen::RowVectorXd>& row, const FrameSums& s) {
  const Candidate& cand = layout.candidates()[c];
  const bool pick = c < layout.pick_count();
  const double aoi = At(row, cand.aoi_column);
  const double tpa = At(row, cand.tpa_column);
  const double same_aoi = pick ? s.pick_aoi : s.place_aoi;
  const double other_aoi = pick ? s.place_aoi : s.pick_aoi;
  const double same_tpa = pick ? s.pick_tpa : s.place_tpa;
  const double other_tpa = pick ? s.place_tpa : s.pick_tpa;
  Eigen::Matrix<double, kFullDims, 1> x;
  // Clamp at 0: the sum-minus-one shortcut may leave −1e-17 where the exact sum is 0.
  x << s.gs, aoi, std::max(0.0, same_aoi - aoi), other_aoi, s.own_aoi, tpa, std::max(0.0, same_tpa - tpa), other_tpa;
  return x;
}

}  // namespace intentscope::intent
