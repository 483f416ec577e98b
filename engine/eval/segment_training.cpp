#include "engine/eval/segment_training.h"

#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"

namespace intentscope::eval {

const std::string& ParticipantOf(const EvaluationData& data, const SegmentFrames& segment) {
  return data.trials[static_cast<std::size_t>(segment.trial)].trial->info.participant;
}

SegmentSequences RearrangeSegments(const EvaluationData& data, const intent::TrainingOptions& options,
                                   const SegmentFilter& keep) {
  std::array<intent::CandidateLayout, 2> layouts;
  for (Hand h : kBothHands)
    layouts[Index(h)] =
        intent::CandidateLayout::Create(data.study->scene, h, data.columns, options.other_hand_as_place_target);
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

  const bool background = options.scoring == intent::Scoring::kLikelihoodRatio;
  for (const intent::CandidateLayout& layout : layouts) {
    const int n = static_cast<int>(layout.candidates().size());
    if (background && (layout.pick_count() < 2 || n - layout.pick_count() < 2))
      throw std::invalid_argument("a likelihood ratio needs at least two pick and two place candidates");
  }
  SegmentSequences out;
  intent::PhaseSequences* sequences[2] = {&out.pick, &out.place};
  for (int p = 0; p < 2; ++p) {
    const std::size_t n = chosen[p].size();
    sequences[p]->target.resize(n);
    if (background) sequences[p]->background.resize(n);
    ParallelFor(n, options.fit.threads, [&](std::size_t i, unsigned) {
      const SegmentFrames& s = *chosen[p][i].segment;
      const intent::CandidateLayout& layout = layouts[Index(s.segment->hand)];
      const auto& features = data.trials[static_cast<std::size_t>(s.trial)].features[Index(s.segment->hand)];
      const int truth = chosen[p][i].candidate;
      sequences[p]->target[i] =
          intent::RearrangedSequence(layout, features, s.first, s.end, truth, options.feature_set);
      if (!background) return;
      const int first = p == 0 ? 0 : layout.pick_count();
      const int end = p == 0 ? layout.pick_count() : static_cast<int>(layout.candidates().size());
      const int other = intent::BackgroundCandidate(truth, first, end, i);
      sequences[p]->background[i] =
          intent::RearrangedSequence(layout, features, s.first, s.end, other, options.feature_set);
    });
  }
  out.participants.assign(participants.begin(), participants.end());
  return out;
}

std::vector<intent::IntentionModel> TrainOnSequences(const EvaluationData& data,
                                                     std::span<const SegmentTraining> models, unsigned threads) {
  std::vector<intent::ModelTraining> inputs;
  inputs.reserve(models.size());
  for (const SegmentTraining& m : models) {
    intent::Provenance provenance = m.provenance;
    if (provenance.study.empty()) provenance.study = data.study->name;
    provenance.participants = m.sequences->participants;
    inputs.push_back({&m.sequences->pick, &m.sequences->place, m.options, std::move(provenance)});
  }
  std::vector<intent::IntentionModel> out = intent::TrainIntentionModels(inputs, threads);
  for (intent::IntentionModel& model : out)
    model.aoi_shapes = data.aoi_shapes;  // whoever scores with it must compute the AOIs alike
  return out;
}

intent::IntentionModel TrainOnSegments(const EvaluationData& data, const intent::TrainingOptions& options,
                                       const SegmentFilter& keep, intent::Provenance provenance) {
  const SegmentSequences sequences = RearrangeSegments(data, options, keep);
  const SegmentTraining one{&sequences, options, std::move(provenance)};
  return std::move(TrainOnSequences(data, std::span(&one, 1), options.fit.threads).front());
}

}  // namespace intentscope::eval
