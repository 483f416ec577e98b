#include "widgets/playback/trial_time.h"

#include <algorithm>

namespace intentscope::widgets {

std::size_t frameAtTime(const study::Trial& trial, double seconds) {
  const std::vector<double>& time = trial.time;
  if (time.empty()) return 0;
  // Half a microsecond of slack so that a time printed from a frame maps back to it.
  const auto after = std::upper_bound(time.begin(), time.end(), seconds + 5e-7);
  if (after == time.begin()) return 0;
  return static_cast<std::size_t>(after - time.begin()) - 1;
}

double trialStart(const study::Trial& trial) { return trial.time.empty() ? 0.0 : trial.time.front(); }
double trialEnd(const study::Trial& trial) { return trial.time.empty() ? 0.0 : trial.time.back(); }

}  // namespace intentscope::widgets
