#include "engine/study/study.h"

namespace intentscope::study {

std::string_view ToString(BlockType type) {
  switch (type) {
    case BlockType::kRight:
      return "right";
    case BlockType::kLeft:
      return "left";
    case BlockType::kHandoverRightToLeft:
      return "handover_rl";
    case BlockType::kHandoverLeftToRight:
      return "handover_lr";
  }
  return "right";
}

std::optional<BlockType> ParseBlockType(std::string_view text) {
  if (text == "right") return BlockType::kRight;
  if (text == "left") return BlockType::kLeft;
  if (text == "handover_rl") return BlockType::kHandoverRightToLeft;
  if (text == "handover_lr") return BlockType::kHandoverLeftToRight;
  return std::nullopt;
}

Hand PickingHand(BlockType type) {
  return (type == BlockType::kRight || type == BlockType::kHandoverRightToLeft) ? Hand::kRight : Hand::kLeft;
}

Hand PlacingHand(BlockType type) {
  return (type == BlockType::kRight || type == BlockType::kHandoverLeftToRight) ? Hand::kRight : Hand::kLeft;
}

std::optional<std::size_t> Trial::ObjectColumn(std::string_view id) const {
  for (std::size_t k = 0; k < object_ids.size(); ++k)
    if (object_ids[k] == id) return k;
  return std::nullopt;
}

std::size_t Study::TrialCount() const {
  std::size_t n = 0;
  for (const Participant& p : participants)
    for (const Block& b : p.blocks) n += b.trials.size();
  return n;
}

const Trial* Study::FindTrial(std::string_view id) const {
  for (const Participant& p : participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials)
        if (t.info.id == id) return &t;
  return nullptr;
}

}  // namespace intentscope::study
