#include "engine/eval/folds.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace intentscope::eval {
namespace {

std::vector<std::string> Participants(int n) {
  std::vector<std::string> p;
  for (int i = 1; i <= n; ++i) p.push_back(fmt::format("P{:02d}", i));
  return p;
}

TEST(FoldsTest, UserFoldsNeverShareAParticipant) {
  const auto participants = Participants(10);
  const auto folds = UserFolds(participants, 5, 42);
  ASSERT_EQ(folds.size(), 5u);
  std::multiset<std::string> tested;
  for (const Fold& f : folds) {
    EXPECT_EQ(f.test_participants.size(), 2u);
    EXPECT_EQ(f.train_participants.size(), 8u);
    for (const std::string& p : f.test_participants) {
      tested.insert(p);
      EXPECT_EQ(std::count(f.train_participants.begin(), f.train_participants.end(), p), 0)
          << p << " is in both the training and the test set of " << f.name;
      EXPECT_TRUE(f.Tests(p, Hand::kLeft));
      EXPECT_FALSE(f.Trains(p, Hand::kRight));
    }
  }
  for (const std::string& p : participants) EXPECT_EQ(tested.count(p), 1u) << p << " tested once";
}

TEST(FoldsTest, AssignmentDependsOnTheSeedOnly) {
  const auto p = Participants(10);
  EXPECT_EQ(UserFolds(p, 5, 7)[0].test_participants, UserFolds(p, 5, 7)[0].test_participants);
  bool any_differs = false;
  for (std::uint64_t seed = 1; seed < 6; ++seed)
    any_differs |= UserFolds(p, 5, seed)[0].test_participants != UserFolds(p, 5, 0)[0].test_participants;
  EXPECT_TRUE(any_differs);
  // Input order does not matter.
  auto reversed = p;
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(UserFolds(reversed, 5, 7)[2].test_participants, UserFolds(p, 5, 7)[2].test_participants);
}

TEST(FoldsTest, HandFoldsTrainOnOneHandAndTestOnTheOther) {
  const auto folds = HandFolds();
  ASSERT_EQ(folds.size(), 2u);
  for (const Fold& f : folds) {
    for (Hand h : kBothHands) EXPECT_NE(f.Trains("P01", h), f.Tests("P01", h)) << f.name;
  }
  EXPECT_TRUE(folds[0].Trains("P03", Hand::kRight));
  EXPECT_TRUE(folds[0].Tests("P03", Hand::kLeft));
  EXPECT_TRUE(folds[1].Trains("P03", Hand::kLeft));
}

TEST(FoldsTest, RejectsImpossibleFoldCounts) {
  EXPECT_THROW(UserFolds(Participants(3), 5, 1), std::invalid_argument);
  EXPECT_THROW(UserFolds(Participants(3), 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace intentscope::eval
