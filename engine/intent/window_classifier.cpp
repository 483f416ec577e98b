#include "engine/intent/window_classifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/intent/window_score.h"

namespace intentscope::intent {

int WindowFrames(double window_s, double frame_rate) {
  return std::max(1, static_cast<int>(std::lround(window_s * frame_rate)));
}

int Predict(const Eigen::Ref<const Eigen::VectorXd>& scores, double threshold) {
  int best = kNoCandidate;
  double best_score = -std::numeric_limits<double>::infinity();
  double second = -std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < scores.size(); ++c) {
    if (scores[c] > best_score) {
      second = best_score;
      best_score = scores[c];
      best = static_cast<int>(c);
    } else if (scores[c] > second) {
      second = scores[c];
    }
  }
  // Candidates whose windows score the same are indistinguishable (e.g. the
  // gaze on no AOI and no TPA yet): that is no evidence for either.
  const bool tie = best_score - second <= kTieTolerance * std::max(1.0, std::abs(best_score));
  return (best != kNoCandidate && best_score > threshold && !tie) ? best : kNoCandidate;
}

StateEmissions::Sample ReducedSample(const CandidateLayout& layout, int c, FeatureSet set,
                                     const Eigen::Ref<const Eigen::RowVectorXd>& row, const FrameSums& sums) {
  const Eigen::Matrix<double, kFullDims, 1> full = Rearrange(layout, c, row, sums);
  const std::vector<int>& dims = Dims(set);
  StateEmissions::Sample x(static_cast<Eigen::Index>(dims.size()));
  for (std::size_t i = 0; i < dims.size(); ++i) x[static_cast<Eigen::Index>(i)] = full[dims[i]];
  return x;
}

WindowClassifier::WindowClassifier(const IntentionModel& model, CandidateLayout layout, double frame_rate)
    : layout_(std::move(layout)),
      feature_set_(model.feature_set),
      pick_(model.pick, model.pick_window_start),
      place_(model.place, model.place_window_start),
      window_frames_(WindowFrames(model.window_s, frame_rate)),
      model_threshold_(model.threshold),
      threshold_(DecisionThreshold(model)) {
  if (model.scoring == Scoring::kLikelihoodRatio) {
    if (!model.background) throw std::invalid_argument("a likelihood-ratio model without background models");
    pick_background_.emplace(model.background->pick, model.background->pick_window_start);
    place_background_.emplace(model.background->place, model.background->place_window_start);
  }
  const int dims = static_cast<int>(Dims(feature_set_).size());
  if (pick_.n_features() != dims || place_.n_features() != dims)
    throw std::invalid_argument(fmt::format("feature set '{}' has {} dimensions but the models have {} and {}",
                                            ToString(feature_set_), dims, pick_.n_features(), place_.n_features()));
}

void WindowClassifier::SetWindowFrames(int frames) { window_frames_ = std::max(1, frames); }

const StateEmissions& WindowClassifier::ModelFor(int candidate) const {
  return candidate < layout_.pick_count() ? pick_ : place_;
}

const StateEmissions* WindowClassifier::BackgroundFor(int candidate) const {
  const auto& background = candidate < layout_.pick_count() ? pick_background_ : place_background_;
  return background ? &*background : nullptr;
}

Eigen::MatrixXd WindowClassifier::Score(const Eigen::Ref<const Eigen::MatrixXd>& features,
                                        const std::vector<int>& frames, double floor) const {
  const int n_cands = static_cast<int>(layout_.candidates().size());
  Eigen::MatrixXd scores(static_cast<Eigen::Index>(frames.size()), n_cands);
  if (frames.empty()) return scores;
  // Emissions are computed once per frame and shared by every window that contains it.
  const int first = std::max(0, frames.front() - window_frames_ + 1);
  const int last = frames.back();
  const int span = last - first + 1;
  // Row-major once: a row of the column-major table passed as a
  // Ref<const RowVectorXd> would be copied into a temporary at every call.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = features.middleRows(first, span);
  std::vector<FrameSums> sums(static_cast<std::size_t>(span));
  for (int t = 0; t < span; ++t) sums[t] = ComputeFrameSums(layout_, rows.row(t));
  std::vector<ScaledEmission> emissions(static_cast<std::size_t>(span));
  std::vector<ScaledEmission> background_emissions(static_cast<std::size_t>(span));
  // A window whose log-likelihood cannot exceed the paper's threshold scores
  // at most (log-likelihood − threshold), so it may be abandoned below that.
  const double likelihood_floor =
      pick_background_ ? model_threshold_ + std::min(0.0, floor) : floor;
  std::vector<StateEmissions::Sample> samples(static_cast<std::size_t>(span));
  for (int c = 0; c < n_cands; ++c) {
    const StateEmissions& model = ModelFor(c);
    const StateEmissions* background = BackgroundFor(c);
    for (int t = 0; t < span; ++t) {
      samples[t] = ReducedSample(layout_, c, feature_set_, rows.row(t), sums[t]);
      model.Emit(samples[t], emissions[t]);
    }
    bool background_emitted = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const int t = frames[i];
      const int n = std::min(window_frames_, t + 1);
      const int start = t - n + 1 - first;
      double score = ForwardWindow(model.StartFor(t - n + 1), model.transmat(), n,
                                   [&](int u) -> const ScaledEmission& { return emissions[start + u]; },
                                   {likelihood_floor, model.max_log_density()});
      if (background) {
        if (score > model_threshold_) {
          // Most candidates of the other phase never get here: emit lazily.
          if (!background_emitted) {
            for (int u = 0; u < span; ++u) background->Emit(samples[u], background_emissions[u]);
            background_emitted = true;
          }
          const double b = ForwardWindow(background->StartFor(t - n + 1), background->transmat(), n,
                                         [&](int u) -> const ScaledEmission& { return background_emissions[start + u]; });
          score = RatioScore(score, b, model_threshold_);
        } else {
          score = RatioScore(score, 0.0, model_threshold_);
        }
      }
      scores(static_cast<Eigen::Index>(i), c) = score;
    }
  }
  return scores;
}

Eigen::MatrixXd WindowClassifier::ScoreAll(const Eigen::Ref<const Eigen::MatrixXd>& features) const {
  std::vector<int> frames(static_cast<std::size_t>(features.rows()));
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = static_cast<int>(i);
  return Score(features, frames);
}

}  // namespace intentscope::intent
