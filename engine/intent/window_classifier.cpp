#include "engine/intent/window_classifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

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
      threshold_(model.threshold) {
  const int dims = static_cast<int>(Dims(feature_set_).size());
  if (pick_.n_features() != dims || place_.n_features() != dims)
    throw std::invalid_argument(fmt::format("feature set '{}' has {} dimensions but the models have {} and {}",
                                            ToString(feature_set_), dims, pick_.n_features(), place_.n_features()));
}

void WindowClassifier::SetWindowFrames(int frames) { window_frames_ = std::max(1, frames); }

const StateEmissions& WindowClassifier::ModelFor(int candidate) const {
  return candidate < layout_.pick_count() ? pick_ : place_;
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
  for (int c = 0; c < n_cands; ++c) {
    const StateEmissions& model = ModelFor(c);
    for (int t = 0; t < span; ++t)
      model.Emit(ReducedSample(layout_, c, feature_set_, rows.row(t), sums[t]), emissions[t]);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const int t = frames[i];
      const int n = std::min(window_frames_, t + 1);
      const int start = t - n + 1 - first;
      scores(static_cast<Eigen::Index>(i), c) =
          ForwardWindow(model.StartFor(t - n + 1), model.transmat(), n,
                        [&](int u) -> const ScaledEmission& { return emissions[start + u]; },
                        {floor, model.max_log_density()});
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
