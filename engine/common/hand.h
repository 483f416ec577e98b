#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace intentscope {

/// Which of the operator's two hands (and grippers). The numeric values are
/// used as array indices (`std::array<T, 2>` indexed by hand) across the engine.
enum class Hand { kLeft = 0, kRight = 1 };

inline constexpr std::array<Hand, 2> kBothHands = {Hand::kLeft, Hand::kRight};

constexpr int Index(Hand hand) { return static_cast<int>(hand); }
constexpr Hand Other(Hand hand) { return hand == Hand::kLeft ? Hand::kRight : Hand::kLeft; }

/// "left" / "right", the spelling used in every file format.
constexpr std::string_view ToString(Hand hand) { return hand == Hand::kLeft ? "left" : "right"; }

inline std::optional<Hand> ParseHand(std::string_view text) {
  if (text == "left") return Hand::kLeft;
  if (text == "right") return Hand::kRight;
  return std::nullopt;
}

}  // namespace intentscope
