#include "engine/intent/bimanual.h"

#include <gtest/gtest.h>

namespace intentscope::intent {
namespace {

using study::Phase;

const std::array<std::string, 2> kGrippers = {"hand_left", "hand_right"};

std::array<HandIntention, 2> Both(HandIntention left, HandIntention right) { return {left, right}; }

TEST(BimanualTest, BothHandsPickingTheSameObjectIsAMultihandPick) {
  const auto b = CombineHands(Both({Phase::kPick, "a3"}, {Phase::kPick, "a3"}), {"", ""}, kGrippers);
  EXPECT_EQ(b.kind, BimanualKind::kMultihandPick);
  EXPECT_EQ(b.target, "a3");
  EXPECT_EQ(CombineHands(Both({Phase::kPick, "a3"}, {Phase::kPick, "a1"}), {"", ""}, kGrippers).kind,
            BimanualKind::kNone);
}

TEST(BimanualTest, PlacingTheSameHeldObjectWithBothHandsIsAMultihandPlace) {
  const auto b = CombineHands(Both({Phase::kPlace, "b1"}, {Phase::kPlace, "b1"}), {"a2", "a2"}, kGrippers);
  EXPECT_EQ(b.kind, BimanualKind::kMultihandPlace);
  EXPECT_EQ(b.target, "b1");
  // Each hand holds its own object: two one-hand places, no bimanual intention.
  EXPECT_EQ(CombineHands(Both({Phase::kPlace, "b1"}, {Phase::kPlace, "b1"}), {"a2", "a4"}, kGrippers).kind,
            BimanualKind::kNone);
}

TEST(BimanualTest, PlaceToTheOtherHandWhileItPicksTheHeldObjectIsAHandOver) {
  // Right holds a5 and "places" it at the left gripper; left "picks" a5.
  const auto b = CombineHands(Both({Phase::kPick, "a5"}, {Phase::kPlace, "hand_left"}), {"", "a5"}, kGrippers);
  EXPECT_EQ(b.kind, BimanualKind::kHandOver);
  EXPECT_EQ(b.from, Hand::kRight);
  EXPECT_EQ(b.to, Hand::kLeft);
  EXPECT_EQ(b.target, "a5");
  // The receiver aims at a different object: no hand-over.
  EXPECT_EQ(CombineHands(Both({Phase::kPick, "a1"}, {Phase::kPlace, "hand_left"}), {"", "a5"}, kGrippers).kind,
            BimanualKind::kNone);
  EXPECT_EQ(ToString(BimanualKind::kHandOver), "hand_over");
}

TEST(BimanualTest, NoPredictionOnEitherHandGivesNothing) {
  EXPECT_EQ(CombineHands(Both({}, {Phase::kPick, "a3"}), {"", ""}, kGrippers).kind, BimanualKind::kNone);
}

}  // namespace
}  // namespace intentscope::intent
