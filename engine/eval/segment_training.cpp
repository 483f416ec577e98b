#include "engine/eval/segment_training.h"

#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"

namespace intentscope::eval {

const std::string& ParticipantOf(const EvaluationData& data, const SegmentFrames& segment) {
  return data.trials[static_cast<std::size_t>(segment.trial)].trial->info.participant;
}

intent::IntentionModel TrainOnSegments(const EvaluationData& data, const intent::TrainingOptions& options,
                                       const SegmentFilter& keep, intent::Provenance provenance) {
  std::array<intent::CandidateLayout, 2> layouts;
  for (Hand h : kBothHands)
    layouts[Index(h)] = intent::CandidateLayout::Create(data.study->scene, h, data.columns,
                                                        options.other_hand_as_place_target);
  struct Chosen {
    const SegmentFrames* segment;
    int candidate;
  };
  std::vector<Chosen> chosen[2];  // by phase
  std::set<std::string> participants;
  for (const SegmentFrames& s : data.segments) {
    if (keep && !keep(data, s)) continue;
    const auto c = layouts[Index(s.segment->hand)].Find(s.segment->target, s.segment->phase);
    if (!c) continue;
    chosen[s.segment->phase == study::Phase::kPick ? 0 : 1].push_back({&s, *c});
    participants.insert(ParticipantOf(data, s));
  }
  if (chosen[0].empty() || chosen[1].empty())
    throw std::invalid_argument(fmt::format("no {} segment to train on", chosen[0].empty() ? "pick" : "place"));

  std::vector<Eigen::MatrixXd> sequences[2];
  for (int p = 0; p < 2; ++p) {
    sequences[p].resize(chosen[p].size());
    ParallelFor(chosen[p].size(), options.fit.threads, [&](std::size_t i, unsigned) {
      const SegmentFrames& s = *chosen[p][i].segment;
      const auto& features = data.trials[static_cast<std::size_t>(s.trial)].features[Index(s.segment->hand)];
      sequences[p][i] = intent::RearrangedSequence(layouts[Index(s.segment->hand)], features, s.first, s.end,
                                                   chosen[p][i].candidate, options.feature_set);
    });
  }
  if (provenance.study.empty()) provenance.study = data.study->name;
  provenance.participants.assign(participants.begin(), participants.end());
  return intent::TrainIntentionModel(sequences[0], sequences[1], options, std::move(provenance));
}

}  // namespace intentscope::eval
