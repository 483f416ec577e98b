#include "engine/intent/fixation_baseline.h"

#include <algorithm>

namespace intentscope::intent {
namespace {

// The winning candidate of `phase_pick`'s phase at one frame, or −1.
int Winner(const CandidateLayout& layout, const Eigen::Ref<const Eigen::MatrixXd>& features, Eigen::Index frame,
           bool pick) {
  const auto& cands = layout.candidates();
  const int begin = pick ? 0 : layout.pick_count();
  const int end = pick ? layout.pick_count() : static_cast<int>(cands.size());
  int best = -1;
  double best_value = 0;
  for (int c = begin; c < end; ++c) {
    if (cands[c].aoi_column < 0) continue;
    const double v = features(frame, cands[c].aoi_column);
    if (v > best_value) {
      best_value = v;
      best = c;
    }
  }
  return best;
}

}  // namespace

std::vector<int> FixationBaseline(const CandidateLayout& layout, const Eigen::Ref<const Eigen::MatrixXd>& features,
                                  int window_frames) {
  const Eigen::Index frames = features.rows();
  const int n_cands = static_cast<int>(layout.candidates().size());
  std::vector<int> out(frames, -1);
  std::vector<int> winners_pick(frames), winners_place(frames);
  for (Eigen::Index t = 0; t < frames; ++t) {
    winners_pick[t] = Winner(layout, features, t, true);
    winners_place[t] = Winner(layout, features, t, false);
  }
  std::vector<int> votes(n_cands);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const bool pick = features(t, layout.gs_column()) < 0.5;
    const std::vector<int>& winners = pick ? winners_pick : winners_place;
    const Eigen::Index start = std::max<Eigen::Index>(0, t - window_frames + 1);
    std::fill(votes.begin(), votes.end(), 0);
    for (Eigen::Index u = start; u <= t; ++u)
      if (winners[u] >= 0) ++votes[winners[u]];
    const auto best = std::max_element(votes.begin(), votes.end());
    const Eigen::Index length = t - start + 1;
    if (best != votes.end() && 2 * *best > length) out[t] = static_cast<int>(best - votes.begin());
  }
  return out;
}

}  // namespace intentscope::intent
