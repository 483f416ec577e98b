#pragma once

// The rule layer of the bimanual architecture (paper §V, SPEC §10): one model
// pair serves both hands; the two one-hand intentions are combined by rules.
//   1. both hands "pick x"                                   → Multihand Pick x
//   2. both hands hold the same object and both "place at y" → Multihand Place y
//   3. hand A "place at hand B" while B "picks the object A holds"
//                                                            → Hand Over A→B

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "engine/common/hand.h"
#include "engine/scene/scene.h"
#include "engine/study/labels.h"

namespace intentscope::intent {

/// One hand's prediction at a frame; `target` is empty for no prediction.
struct HandIntention {
  study::Phase phase = study::Phase::kPick;
  std::string target;
  bool has_prediction() const { return !target.empty(); }
};

enum class BimanualKind { kNone, kMultihandPick, kMultihandPlace, kHandOver };

std::string_view ToString(BimanualKind kind);  ///< "none", "multihand_pick", "multihand_place", "hand_over"

struct BimanualIntention {
  BimanualKind kind = BimanualKind::kNone;
  std::string target;        ///< the object (pick), the location (place) or the object handed over
  std::optional<Hand> from;  ///< hand over: the giving hand
  std::optional<Hand> to;    ///< hand over: the receiving hand
};

/// `intentions` and `held` are indexed by Index(Hand); `held[h]` is the id of
/// the object hand h holds (empty if none); `gripper_id[h]` is the scene id of
/// hand h's gripper (the place target that means "to that hand").
/// The scene ids of the two hands' grippers, indexed by Index(Hand) (empty
/// for a hand the scene has no gripper for): CombineHands' `gripper_id`.
std::array<std::string, 2> GripperIds(const scene::Scene& scene);

BimanualIntention CombineHands(const std::array<HandIntention, 2>& intentions, const std::array<std::string, 2>& held,
                               const std::array<std::string, 2>& gripper_id);

}  // namespace intentscope::intent
