#include "engine/eval/model_test.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/common/parallel_for.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/trial_decision.h"

namespace intentscope::eval {

void EarlinessCounts::Merge(const EarlinessCounts& o) {
  for (int i = 0; i < kEarlinessSteps; ++i) {
    samples[i] += o.samples[i];
    predicted[i] += o.predicted[i];
    correct[i] += o.correct[i];
  }
}

void RuleOutcome::Merge(const RuleOutcome& o) {
  confusion.Merge(o.confusion);
  pick_place_confusions += o.pick_place_confusions;
  for (int p = 0; p < 2; ++p) earliness[p].Merge(o.earliness[p]);
  threshold = o.threshold;
  outcomes.insert(outcomes.end(), o.outcomes.begin(), o.outcomes.end());
}

std::vector<std::string> ClassLabels(const EvaluationData& data, bool other_hand_as_place_target) {
  const auto layout =
      intent::CandidateLayout::Create(data.study->scene, Hand::kRight, data.columns, other_hand_as_place_target);
  std::vector<std::string> labels;
  for (const intent::Candidate& c : layout.candidates())
    labels.push_back(c.phase == study::Phase::kPlace && c.id.rfind("hand_", 0) == 0 ? "other hand" : c.id);
  return labels;
}

std::vector<std::string> ClassColors(const study::Study& study, const std::vector<std::string>& class_labels) {
  std::vector<std::string> colors;
  for (const std::string& label : class_labels) {
    const auto& objects = study.scene.objects();
    const auto it =
        std::find_if(objects.begin(), objects.end(), [&](const scene::SceneObject& o) { return o.id == label; });
    colors.push_back(it != objects.end() ? it->color : std::string());
  }
  return colors;
}

std::vector<SampleOutcome> SamplesOf(const EvaluationData& data, const std::vector<ScoredOutcome>& outcomes) {
  std::vector<SampleOutcome> samples;
  samples.reserve(outcomes.size());
  for (const ScoredOutcome& o : outcomes) {
    const SegmentFrames& s = data.segments.at(static_cast<std::size_t>(o.segment));
    const std::vector<double>& time = data.trials[static_cast<std::size_t>(s.trial)].trial->time;
    samples.push_back(
        {s.trial, s.segment->hand, o.frame, time[static_cast<std::size_t>(o.frame)], o.truth, o.predicted, o.score});
  }
  std::sort(samples.begin(), samples.end(), [](const SampleOutcome& a, const SampleOutcome& b) {
    return std::tie(a.trial, a.hand, a.frame) < std::tie(b.trial, b.hand, b.frame);
  });
  return samples;
}

RuleOutcomes TestModel(const EvaluationData& data, const intent::IntentionModel& model, const Fold& fold,
                       const ModelTestOptions& options) {
  using intent::CandidateLayout;
  using intent::WindowClassifier;
  const double frame_rate = data.study->frame_rate;
  std::array<CandidateLayout, 2> layouts;
  std::array<std::optional<WindowClassifier>, 2> classifiers;
  for (Hand h : kBothHands) {
    layouts[Index(h)] = CandidateLayout::Create(data.study->scene, h, data.columns, model.other_hand_as_place_target);
    classifiers[Index(h)].emplace(model, layouts[Index(h)], frame_rate);
    if (options.window_frames > 0) classifiers[Index(h)]->SetWindowFrames(options.window_frames);
  }
  const int classes = static_cast<int>(layouts[0].candidates().size());
  const bool both_rules = model.scoring == intent::Scoring::kLikelihoodRatio;
  const auto truth_of = [&](const SegmentFrames& s) {
    return layouts[Index(s.segment->hand)].Find(s.segment->target, s.segment->phase);
  };
  std::vector<const SegmentFrames*> tested;
  for (const SegmentFrames& s : data.segments)
    if (fold.Tests(ParticipantOf(data, s), s.segment->hand) && truth_of(s)) tested.push_back(&s);

  const auto empty = [&] {
    RuleOutcomes out;
    out[0].emplace(classes);
    if (both_rules) out[1].emplace(classes);
    return out;
  };
  const unsigned workers = options.threads == 0 ? DefaultThreadCount() : options.threads;
  std::vector<RuleOutcomes> partial(workers, empty());
  const int stride = std::max(1, options.stride);
  ParallelFor(tested.size(), workers, [&](std::size_t i, unsigned worker) {
    if (options.cancel && options.cancel->load()) throw Cancelled();
    const SegmentFrames& s = *tested[i];
    const CandidateLayout& layout = layouts[Index(s.segment->hand)];
    const WindowClassifier& classifier = *classifiers[Index(s.segment->hand)];
    const Eigen::MatrixXd& features = data.trials[static_cast<std::size_t>(s.trial)].features[Index(s.segment->hand)];
    const int truth = *truth_of(s);
    const int phase = s.segment->phase == study::Phase::kPick ? 0 : 1;
    std::vector<int> frames;
    for (int t = s.first; t < s.end; t += stride) frames.push_back(t);
    // Earliness frames: the last frame, then one every 100 ms before it.
    std::array<int, kEarlinessSteps> early_frames{};
    for (int k = 0; k < kEarlinessSteps; ++k) {
      const int f = s.end - 1 - static_cast<int>(std::lround(0.1 * (kEarlinessSteps - 1 - k) * frame_rate));
      early_frames[k] = options.earliness && f >= s.first ? f : -1;
    }
    // One scoring pass; a ratio model's windows decide both rules.
    std::array<intent::FrameDecisions, 2> decided;
    if (both_rules)
      decided = intent::DecideFramesBothRules(classifier, features, frames);
    else
      decided[0] = intent::DecideFrames(classifier, features, frames, intent::ScoredWindows::kPossibleWinners);
    for (int rule = 0; rule < (both_rules ? 2 : 1); ++rule) {
      RuleOutcome& out = *partial[worker][rule];
      const intent::FrameDecisions& d = decided[rule];
      out.threshold = d.threshold;
      for (std::size_t r = 0; r < frames.size(); ++r) {
        const int predicted = d.predicted[r];
        out.confusion.Add(truth, predicted);
        if (options.outcomes)
          out.outcomes.push_back(
              {truth, predicted,
               predicted == intent::kNoCandidate ? 0.0 : d.scores(static_cast<Eigen::Index>(r), predicted),
               static_cast<int>(&s - data.segments.data()), frames[r]});
        if (predicted != intent::kNoCandidate && (predicted < layout.pick_count()) != (phase == 0))
          ++out.pick_place_confusions;
        for (int k = 0; k < kEarlinessSteps; ++k) {
          if (early_frames[k] != frames[r]) continue;
          out.earliness[phase].samples[k] += 1;
          if (predicted != intent::kNoCandidate) out.earliness[phase].predicted[k] += 1;
          if (predicted == truth) out.earliness[phase].correct[k] += 1;
        }
      }
    }
  });
  RuleOutcomes total = empty();
  for (const RuleOutcomes& p : partial)
    for (int rule = 0; rule < 2; ++rule)
      if (p[rule]) total[rule]->Merge(*p[rule]);
  return total;
}

}  // namespace intentscope::eval
