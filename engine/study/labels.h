#pragma once

// Labels: segments of a trial that say which intention was being carried out.
// They are kept apart from the recordings (SPEC §2) so that relabeling never
// rewrites a recording.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/hand.h"
#include "engine/study/study.h"

namespace intentscope::study {

enum class Phase { kPick, kPlace };

std::string_view ToString(Phase phase);  ///< "pick" / "place"
std::optional<Phase> ParsePhase(std::string_view text);

/// One labeled segment: `hand` carries out `phase` towards `target` (a scene
/// object id) from `start` to `end` (s, trial time, start < end).
struct Segment {
  std::string trial;
  Hand hand = Hand::kRight;
  Phase phase = Phase::kPick;
  double start = 0.0;
  double end = 0.0;
  std::string target;
};

using Labels = std::vector<Segment>;

/// Whether `target` may be the target of `hand`'s `phase` segment: a pickable
/// object for a pick; a placeable object, or the other hand's gripper (a
/// hand-over, SPEC §10), for a place.
bool IsValidTarget(const scene::Scene& scene, std::string_view target, Hand hand, Phase phase);

/// The default labels of SPEC §2, derived from the trigger: pick = trial start
/// → first press of the picking hand; place = that press → release of the
/// placing hand (in handover trials: the receiving hand's press → its
/// release). A trial whose trigger never shows the expected edges gets no
/// segment for the missing phase, nor does a phase whose target is empty
/// (an imported trial without a pick or place target, TrialInfo).
Labels DefaultLabels(const Study& study);
Labels DefaultLabels(const Trial& trial);

}  // namespace intentscope::study
