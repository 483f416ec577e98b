#include "engine/study/labels.h"

#include <cstddef>

namespace intentscope::study {
namespace {

// First frame at or after `from` where the hand's trigger goes to `pressed`.
std::optional<std::size_t> FindEdge(const Trial& trial, Hand hand, std::size_t from, bool pressed) {
  const auto& samples = trial.hands[Index(hand)];
  for (std::size_t i = from; i < samples.size(); ++i) {
    const bool before = i == 0 ? false : samples[i - 1].trigger;
    if (samples[i].trigger == pressed && before != pressed) return i;
  }
  return std::nullopt;
}

}  // namespace

std::string_view ToString(Phase phase) { return phase == Phase::kPick ? "pick" : "place"; }

std::optional<Phase> ParsePhase(std::string_view text) {
  if (text == "pick") return Phase::kPick;
  if (text == "place") return Phase::kPlace;
  return std::nullopt;
}

bool IsValidTarget(const scene::Scene& scene, std::string_view target, Hand hand, Phase phase) {
  const auto index = scene.IndexOf(target);
  if (!index) return false;
  const scene::SceneObject& object = scene.object(*index);
  if (phase == Phase::kPick) return object.kind == scene::ObjectKind::kPickable;
  return object.kind == scene::ObjectKind::kPlaceable ||
         (object.kind == scene::ObjectKind::kHand && object.hand == Other(hand));
}

Labels DefaultLabels(const Trial& trial) {
  Labels labels;
  if (trial.FrameCount() < 2) return labels;
  const Hand picker = PickingHand(trial.info.block);
  const Hand placer = PlacingHand(trial.info.block);

  const auto pick_press = FindEdge(trial, picker, 0, true);
  if (!pick_press || *pick_press == 0) return labels;
  if (!trial.info.pick_target.empty())
    labels.push_back(
        {trial.info.id, picker, Phase::kPick, trial.time.front(), trial.time[*pick_press], trial.info.pick_target});

  // One-handed: place runs from the pick press to the release. Handover: from
  // the receiving hand's press to its release.
  const auto place_press = picker == placer ? pick_press : FindEdge(trial, placer, *pick_press, true);
  if (!place_press) return labels;
  const auto release = FindEdge(trial, placer, *place_press + 1, false);
  if (!release || trial.info.place_target.empty()) return labels;
  labels.push_back(
      {trial.info.id, placer, Phase::kPlace, trial.time[*place_press], trial.time[*release], trial.info.place_target});
  return labels;
}

Labels DefaultLabels(const Study& study) {
  Labels labels;
  for (const Participant& p : study.participants)
    for (const Block& b : p.blocks)
      for (const Trial& t : b.trials) {
        Labels one = DefaultLabels(t);
        labels.insert(labels.end(), one.begin(), one.end());
      }
  return labels;
}

}  // namespace intentscope::study
