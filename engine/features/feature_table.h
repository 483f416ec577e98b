#pragma once

// The per-frame raw feature table of one trial and one hand (SPEC §4–§5,
// docs/FORMAT.md "Feature CSV"): a plain column-major Eigen matrix, one row
// per frame of the trial's timeline, with named columns
//
//   col 0        "time"            s, trial time
//   col 1        "gs"              grasping state: the row's hand's trigger, 0/1
//   cols 2 …     "aoi_<id>"        P(AOI = o | gaze) for every AOI in AOI order
//                                  (pickables, placeables, hand_left, hand_right;
//                                  gaze/aoi_renderer.h), normalized over AOIs
//   then         "tpa_<id>"        TPA(o) for pickables, placeables and both
//                                  grippers (motion/tpa_extractor.h); a hand is
//                                  never its own target, so its own gripper's
//                                  column is 0 in its rows
//
// The column set depends on the scene only — the same for both hands and
// every trial — so rows of any table line up, and a window of frames
// [t0, t0 + n) over the features is the block values.block(t0, kGsColumn,
// n, FeatureCount()) (columns contiguous, rows strided: cheap to slice).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "engine/common/hand.h"
#include "engine/scene/scene.h"

namespace intentscope::features {

/// Which hand a table describes: a fixed hand, or the acting hand — the
/// picking hand up to the end of the trial's pick segment (its trigger
/// press), the placing hand from then on (per the block type).
enum class HandChoice { kLeft, kRight, kActing };

std::string_view ToString(HandChoice choice);  ///< "left", "right", "acting"
std::optional<HandChoice> ParseHandChoice(std::string_view text);

/// The column layout of a scene's feature tables.
class FeatureColumns {
 public:
  static constexpr int kTimeColumn = 0;
  static constexpr int kGsColumn = 1;

  /// `with_tpa` false leaves the TPA columns out (gaze-only tables).
  FeatureColumns(const scene::Scene& scene, bool with_tpa);

  const std::vector<std::string>& names() const { return names_; }
  int size() const { return static_cast<int>(names_.size()); }
  int aoi_begin() const { return 2; }
  int aoi_count() const { return static_cast<int>(aoi_ids_.size()); }
  int tpa_begin() const { return 2 + aoi_count(); }
  int tpa_count() const { return static_cast<int>(tpa_ids_.size()); }
  /// Object ids of the AOI and TPA columns, in column order.
  const std::vector<std::string>& aoi_ids() const { return aoi_ids_; }
  const std::vector<std::string>& tpa_ids() const { return tpa_ids_; }
  /// Column of a name ("gs", "aoi_a3", …), if present.
  std::optional<int> Find(std::string_view name) const;

 private:
  std::vector<std::string> aoi_ids_;
  std::vector<std::string> tpa_ids_;
  std::vector<std::string> names_;
};

struct FeatureTable {
  std::string trial;  ///< trial id
  HandChoice choice = HandChoice::kRight;
  std::vector<Hand> hand;            ///< per frame: the hand the row describes
  std::vector<std::string> columns;  ///< FeatureColumns::names()
  Eigen::MatrixXd values;            ///< frames × columns.size(), column-major, all finite

  Eigen::Index FrameCount() const { return values.rows(); }
};

}  // namespace intentscope::features
