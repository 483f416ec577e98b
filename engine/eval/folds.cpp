#include "engine/eval/folds.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

namespace intentscope::eval {
namespace {

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

bool Fold::Trains(const std::string& participant, Hand hand) const {
  if (train_hand && *train_hand != hand) return false;
  return train_participants.empty() || Contains(train_participants, participant);
}

bool Fold::Tests(const std::string& participant, Hand hand) const {
  if (test_hand && *test_hand != hand) return false;
  return test_participants.empty() || Contains(test_participants, participant);
}

std::vector<Fold> UserFolds(const std::vector<std::string>& participants, int k, std::uint64_t seed) {
  const int n = static_cast<int>(participants.size());
  if (k < 2 || k > n) throw std::invalid_argument(fmt::format("cannot make {} user folds from {} participants", k, n));
  std::vector<std::string> order = participants;
  std::sort(order.begin(), order.end());
  // Fisher–Yates on the raw engine output: portable across standard libraries.
  std::mt19937_64 rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng() % static_cast<std::uint64_t>(i + 1)]);

  std::vector<Fold> folds(k);
  for (int i = 0; i < n; ++i) folds[i % k].test_participants.push_back(order[i]);
  for (int f = 0; f < k; ++f) {
    folds[f].name = fmt::format("users-{}", f + 1);
    std::sort(folds[f].test_participants.begin(), folds[f].test_participants.end());
    for (const std::string& p : order)
      if (!Contains(folds[f].test_participants, p)) folds[f].train_participants.push_back(p);
    std::sort(folds[f].train_participants.begin(), folds[f].train_participants.end());
  }
  return folds;
}

std::vector<Fold> HandFolds() {
  Fold right;
  right.name = "hands-train-right";
  right.train_hand = Hand::kRight;
  right.test_hand = Hand::kLeft;
  Fold left;
  left.name = "hands-train-left";
  left.train_hand = Hand::kLeft;
  left.test_hand = Hand::kRight;
  return {right, left};
}

}  // namespace intentscope::eval
