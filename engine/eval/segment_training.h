#pragma once

// Training an intention model on the labeled segments of an evaluation data
// set: the one path that `intentscope-cli train`, the cross-validation folds
// and the desktop tool share, so a model trained anywhere is the same model.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "engine/eval/dataset.h"
#include "engine/intent/intention_model.h"
#include "engine/intent/training.h"

namespace intentscope::eval {

/// Which segments a model trains on (e.g. a fold's participants and hand).
using SegmentFilter = std::function<bool(const EvaluationData& data, const SegmentFrames& segment)>;

/// Rearranges every segment that `keep` accepts (all, if empty) for its true
/// target (and, for a likelihood ratio, each also for a non-target candidate,
/// intent::BackgroundCandidate) — segments whose target is no candidate of their hand are skipped —
/// and fits the pick and place models (intent::TrainIntentionModel) with
/// `options`. `provenance.study` is filled in if empty and
/// `provenance.participants` is set to the participants actually used.
/// Throws std::invalid_argument if no pick or no place segment remains.
intent::IntentionModel TrainOnSegments(const EvaluationData& data, const intent::TrainingOptions& options,
                                       const SegmentFilter& keep = {}, intent::Provenance provenance = {});

/// TrainOnSegments' first half: the rearranged sequences, and the
/// participants they come from (sorted). Throws as TrainOnSegments does.
struct SegmentSequences {
  intent::PhaseSequences pick, place;
  std::vector<std::string> participants;
};
SegmentSequences RearrangeSegments(const EvaluationData& data, const intent::TrainingOptions& options,
                                   const SegmentFilter& keep = {});

/// TrainOnSegments' second half for several models at once (the
/// cross-validation folds; intent::TrainIntentionModels): each model is fitted
/// on its `sequences` (of `data`) with its `options`; its provenance gets the
/// study (if it names none) and the sequences' participants, and the model
/// the AOI geometry of `data`'s features.
struct SegmentTraining {
  const SegmentSequences* sequences = nullptr;
  intent::TrainingOptions options;
  intent::Provenance provenance;
};
std::vector<intent::IntentionModel> TrainOnSequences(const EvaluationData& data,
                                                     std::span<const SegmentTraining> models, unsigned threads);

/// The participant of a segment's trial.
const std::string& ParticipantOf(const EvaluationData& data, const SegmentFrames& segment);

}  // namespace intentscope::eval
