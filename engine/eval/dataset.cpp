#include "engine/eval/dataset.h"

#include <algorithm>

namespace intentscope::eval {

void EvaluationData::ResolveSegments() {
  std::unordered_map<std::string, int> index;
  for (std::size_t i = 0; i < trials.size(); ++i) index[trials[i].trial->info.id] = static_cast<int>(i);
  segments.clear();
  for (const study::Segment& s : labels) {
    auto it = index.find(s.trial);
    if (it == index.end()) continue;
    const std::vector<double>& time = trials[static_cast<std::size_t>(it->second)].trial->time;
    const auto first = std::lower_bound(time.begin(), time.end(), s.start - 1e-9) - time.begin();
    const auto end = std::lower_bound(time.begin(), time.end(), s.end - 1e-9) - time.begin();
    if (end <= first) continue;
    segments.push_back({&s, it->second, static_cast<int>(first), static_cast<int>(end)});
  }
}

}  // namespace intentscope::eval
