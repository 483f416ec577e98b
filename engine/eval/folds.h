#pragma once

// Cross-validation splits of SPEC §9.
//   Users: k folds (default 5) of disjoint participant groups (2 each in the
//   demo study), assigned by a seeded shuffle; train on the rest.
//   Hands: 2 folds; train on every right-hand segment and test on every
//   left-hand one, and vice versa (participants are shared by design).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/hand.h"

namespace intentscope::eval {

struct Fold {
  std::string name;                             ///< "users-1", "hands-train-right", …
  std::vector<std::string> test_participants;   ///< empty = every participant
  std::vector<std::string> train_participants;  ///< empty = every participant
  std::optional<Hand> train_hand;               ///< nullopt = both hands
  std::optional<Hand> test_hand;

  bool Trains(const std::string& participant, Hand hand) const;
  bool Tests(const std::string& participant, Hand hand) const;
};

/// `k` folds over `participants` (k ≤ participants.size(); sizes differ by at
/// most one), shuffled deterministically by `seed`. Throws
/// std::invalid_argument if k < 2 or k > participants.size().
std::vector<Fold> UserFolds(const std::vector<std::string>& participants, int k, std::uint64_t seed);

std::vector<Fold> HandFolds();

}  // namespace intentscope::eval
