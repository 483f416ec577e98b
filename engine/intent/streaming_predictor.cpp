#include "engine/intent/streaming_predictor.h"

#include <algorithm>
#include <stdexcept>

#include "engine/intent/window_classifier.h"
#include "engine/intent/window_score.h"

namespace intentscope::intent {

StreamingPredictor::StreamingPredictor(const IntentionModel& model, const scene::Scene& scene, double frame_rate,
                                       const features::FeatureOptions& options)
    : features_(scene, frame_rate, options),
      feature_set_(model.feature_set),
      model_threshold_(model.threshold),
      threshold_(DecisionThreshold(model)),
      pick_(model.pick, model.pick_window_start),
      place_(model.place, model.place_window_start),
      window_frames_(WindowFrames(model.window_s, frame_rate)) {
  if (model.scoring == Scoring::kLikelihoodRatio) {
    if (!model.background) throw std::invalid_argument("a likelihood-ratio model without background models");
    pick_background_.emplace(model.background->pick, model.background->pick_window_start);
    place_background_.emplace(model.background->place, model.background->place_window_start);
  }
  for (Hand h : kBothHands) {
    layouts_[Index(h)] =
        CandidateLayout::Create(scene, h, features_.columns().names(), model.other_hand_as_place_target);
    const std::size_t n = layouts_[Index(h)].candidates().size();
    emissions_[Index(h)].resize(n * static_cast<std::size_t>(window_frames_));
    for (ScaledEmission& e : emissions_[Index(h)]) e.b.resize(pick_.n_states());
    if (pick_background_) background_emissions_[Index(h)] = emissions_[Index(h)];
    for (int m = 0; m < (pick_background_ ? 2 : 1); ++m) {
      prefix_[m][Index(h)].resize(n);
      suffix_[m][Index(h)].resize(2 * n * static_cast<std::size_t>(window_frames_));
    }
    scores_[Index(h)].assign(n, 0.0);
    held_ids_[Index(h)].reserve(64);
    output_.hands[Index(h)].intention.target.reserve(64);
  }
  gripper_id_ = GripperIds(scene);
  output_.bimanual.target.reserve(64);
}

void StreamingPredictor::Reset(std::span<const std::string> object_ids) {
  features_.Reset(object_ids, {true, true});
  object_ids_.assign(object_ids.begin(), object_ids.end());
  frame_ = 0;
}

const StreamingOutput& StreamingPredictor::Push(const features::FrameInput& frame) {
  features_.Update(frame);
  const int window = window_frames_;
  const int slot = static_cast<int>(frame_ % window);
  std::array<HandIntention, 2> intentions;
  for (Hand h : kBothHands) {
    const CandidateLayout& layout = layouts_[Index(h)];
    const Eigen::RowVectorXd& row = features_.row(h);
    const FrameSums sums = ComputeFrameSums(layout, row);
    std::vector<ScaledEmission>& ring = emissions_[Index(h)];
    std::vector<double>& scores = scores_[Index(h)];
    for (int c = 0; c < static_cast<int>(scores.size()); ++c) {
      const bool pick = c < layout.pick_count();
      const StateEmissions& model = pick ? pick_ : place_;
      const StateEmissions::Sample x = ReducedSample(layout, c, feature_set_, row, sums);
      ScaledEmission* base = ring.data() + static_cast<std::ptrdiff_t>(c) * window;
      model.Emit(x, base[slot]);
      double score = ScoreWindow(h, 0, model, c, base);
      if (pick_background_) {
        // Every frame is emitted and multiplied in (a later window may need
        // it); the window itself is only scored where the paper's rule
        // holds, as in WindowClassifier.
        const StateEmissions& background = pick ? *pick_background_ : *place_background_;
        ScaledEmission* bg = background_emissions_[Index(h)].data() + static_cast<std::ptrdiff_t>(c) * window;
        background.Emit(x, bg[slot]);
        const double b = ScoreWindow(h, 1, background, c, bg);
        score = RatioScore(score, score > model_threshold_ ? b : 0.0, model_threshold_);
      }
      scores[static_cast<std::size_t>(c)] = score;
    }
    HandPrediction& out = output_.hands[Index(h)];
    out.scores = scores;
    out.candidate =
        Predict(Eigen::Map<const Eigen::VectorXd>(scores.data(), static_cast<Eigen::Index>(scores.size())), threshold_);
    out.intention.target.clear();
    if (out.candidate != kNoCandidate) {
      out.intention.phase = layout.candidates()[static_cast<std::size_t>(out.candidate)].phase;
      out.intention.target.assign(layout.candidates()[static_cast<std::size_t>(out.candidate)].id);
    }
    intentions[Index(h)] = out.intention;
    const int held = features_.held(h);
    held_ids_[Index(h)].clear();
    if (held >= 0) held_ids_[Index(h)].assign(object_ids_[static_cast<std::size_t>(held)]);
  }
  output_.bimanual = CombineHands(intentions, held_ids_, gripper_id_);
  ++frame_;
  return output_;
}

double StreamingPredictor::ScoreWindow(Hand hand, int model_index, const StateEmissions& model, int c,
                                       const ScaledEmission* ring) {
  const int w = window_frames_;
  const int t = static_cast<int>(frame_);
  const int s = t - static_cast<int>(std::min<long>(frame_ + 1, w)) + 1;
  const auto emission_at = [&](int u) -> const ScaledEmission& { return ring[u % w]; };
  if (model.n_states() != 4) {
    return ForwardWindow(model.StartFor(s), model.transmat(), t - s + 1,
                         [&](int u) -> const ScaledEmission& { return emission_at(s + u); });
  }
  // The block products, in WindowClassifier's order (SpanProducts).
  const Eigen::Matrix4d a = model.transmat();
  const std::size_t n = prefix_[model_index][Index(hand)].size();
  BlockProduct& prefix = prefix_[model_index][Index(hand)][static_cast<std::size_t>(c)];
  BlockProduct* suffixes = suffix_[model_index][Index(hand)].data();
  const auto suffix_at = [&](int u) -> BlockProduct& {
    const std::size_t parity = static_cast<std::size_t>((u < w ? 0 : u / w) & 1);
    return suffixes[(parity * n + static_cast<std::size_t>(c)) * static_cast<std::size_t>(w) +
                    static_cast<std::size_t>(u % w)];
  };
  if (t >= 1) {
    AdvancePrefix(prefix, t, w, a, emission_at(t));
    if (t == BlockEnd(t, w)) BuildSuffixes(t, BlockStart(t, w), a, suffix_at, emission_at);
  }
  const WindowSplit split = SplitWindow(s, t, w);
  if (!split.valid) {
    return ForwardWindow(model.StartFor(s), model.transmat(), t - s + 1,
                         [&](int u) -> const ScaledEmission& { return emission_at(s + u); });
  }
  return WindowLogLikelihood(model.StartFor(s), model.transmat(), s, t, split.suffix ? &suffix_at(s + 1) : nullptr,
                             split.prefix ? &prefix : nullptr, emission_at);
}

}  // namespace intentscope::intent
