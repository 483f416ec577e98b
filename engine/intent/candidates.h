#pragma once

// Which intentions a hand can have in a scene, and where each candidate's
// AOI and TPA values sit in a per-frame raw feature row.
//
// A raw feature row (one frame, one hand) has named columns: "gs" (grasp
// trigger, 0/1), "aoi_<object id>" for every AOI object and "tpa_<object id>"
// for every TPA target (docs/FORMAT.md, "Feature CSV"). Pick candidates are the
// scene's pickables; place candidates its placeables and — when
// `other_hand_as_place_target` — the other hand's gripper (SPEC §10). A
// missing column reads as 0 (e.g. no TPA columns when only gaze was computed).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/common/hand.h"
#include "engine/intent/feature_set.h"
#include "engine/scene/scene.h"
#include "engine/study/labels.h"

namespace intentscope::intent {

struct Candidate {
  std::string id;       ///< scene object id of the target
  study::Phase phase;   ///< pick or place
  int aoi_column = -1;  ///< column of AOI(id) in the raw row, -1 if absent
  int tpa_column = -1;  ///< column of TPA(id) in the raw row, -1 if absent
};

/// The candidates of one hand and the column indices that the rearrangement
/// needs. Built once per (scene, hand, column list); cheap to copy.
class CandidateLayout {
 public:
  /// Throws std::invalid_argument if `columns` has no "gs" column.
  static CandidateLayout Create(const scene::Scene& scene, Hand hand, const std::vector<std::string>& columns,
                                bool other_hand_as_place_target);

  Hand hand() const { return hand_; }
  /// Pick candidates first, then place candidates, in scene order.
  const std::vector<Candidate>& candidates() const { return candidates_; }
  int pick_count() const { return pick_count_; }
  /// Index into candidates() of the candidate with this target id and phase.
  std::optional<int> Find(const std::string& id, study::Phase phase) const;

  int gs_column() const { return gs_column_; }
  int own_gripper_aoi_column() const { return own_aoi_column_; }

 private:
  Hand hand_ = Hand::kRight;
  std::vector<Candidate> candidates_;
  int pick_count_ = 0;
  int gs_column_ = -1;
  int own_aoi_column_ = -1;
};

/// Per-frame sums that every candidate's rearrangement shares, so that
/// rearranging for all candidates costs O(candidates), not O(candidates²).
struct FrameSums {
  double gs = 0;
  double own_aoi = 0;
  double pick_aoi = 0;   ///< Σ over pick candidates
  double place_aoi = 0;  ///< Σ over place candidates
  double pick_tpa = 0;
  double place_tpa = 0;
};

/// `row` is one frame's raw feature row (columns as given to Create).
FrameSums ComputeFrameSums(const CandidateLayout& layout, const Eigen::Ref<const Eigen::RowVectorXd>& row);

/// The full 8-vector of SPEC §6 for candidate `c` (index into candidates()).
Eigen::Matrix<double, kFullDims, 1> Rearrange(const CandidateLayout& layout, int c,
                                              const Eigen::Ref<const Eigen::RowVectorXd>& row, const FrameSums& sums);

}  // namespace intentscope::intent
