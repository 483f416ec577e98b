#include "engine/intent/bimanual.h"

namespace intentscope::intent {

std::string_view ToString(BimanualKind kind) {
  switch (kind) {
    case BimanualKind::kNone:
      return "none";
    case BimanualKind::kMultihandPick:
      return "multihand_pick";
    case BimanualKind::kMultihandPlace:
      return "multihand_place";
    case BimanualKind::kHandOver:
      return "hand_over";
  }
  return "none";
}

BimanualIntention CombineHands(const std::array<HandIntention, 2>& intentions, const std::array<std::string, 2>& held,
                               const std::array<std::string, 2>& gripper_id) {
  using study::Phase;
  const HandIntention& l = intentions[Index(Hand::kLeft)];
  const HandIntention& r = intentions[Index(Hand::kRight)];
  if (!l.has_prediction() || !r.has_prediction()) return {};

  if (l.phase == Phase::kPick && r.phase == Phase::kPick && l.target == r.target)
    return {BimanualKind::kMultihandPick, l.target, std::nullopt, std::nullopt};

  const std::string& held_l = held[Index(Hand::kLeft)];
  if (l.phase == Phase::kPlace && r.phase == Phase::kPlace && l.target == r.target && !held_l.empty() &&
      held_l == held[Index(Hand::kRight)])
    return {BimanualKind::kMultihandPlace, l.target, std::nullopt, std::nullopt};

  for (Hand giver : kBothHands) {
    const Hand receiver = Other(giver);
    const HandIntention& g = intentions[Index(giver)];
    const HandIntention& rc = intentions[Index(receiver)];
    const std::string& object = held[Index(giver)];
    if (g.phase == Phase::kPlace && g.target == gripper_id[Index(receiver)] && rc.phase == Phase::kPick &&
        !object.empty() && rc.target == object)
      return {BimanualKind::kHandOver, object, giver, receiver};
  }
  return {};
}

std::array<std::string, 2> GripperIds(const scene::Scene& scene) {
  std::array<std::string, 2> ids;
  for (Hand h : kBothHands)
    if (auto g = scene.HandIndex(h)) ids[Index(h)] = scene.object(*g).id;
  return ids;
}

}  // namespace intentscope::intent
