#include "engine/intent/window_classifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/intent/window_products.h"
#include "engine/intent/window_score.h"

namespace intentscope::intent {

int WindowFrames(double window_s, double frame_rate) {
  return std::max(1, static_cast<int>(std::lround(window_s * frame_rate)));
}

int Predict(const CandidateScores& scores, double threshold) {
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

namespace {

// Window log-likelihoods of one model over the frames [first, first + span)
// of a Score call: from block products (window_products.h, built on first
// use, in the order StreamingPredictor builds them) for K = 4, else — or for
// a window longer than a block — by the forward recursion. Prefixes whose
// block starts before `first` are never needed (every window starts at or
// after it) and are not built.
class SpanWindows {
 public:
  SpanWindows(const std::vector<ScaledEmission>& emissions, int first, int span, int w)
      : e_(emissions), first_(first), span_(span), w_(w) {}

  void Reset(const StateEmissions& model) {
    model_ = &model;
    built_ = false;
  }

  double LogLikelihood(int s, int t) {
    const auto emission = [&](int u) -> const ScaledEmission& { return e_[static_cast<std::size_t>(u - first_)]; };
    const WindowSplit split = SplitWindow(s, t, w_);
    if (model_->n_states() != 4 || !split.valid)
      return ForwardWindow(model_->StartFor(s), model_->transmat(), t - s + 1,
                           [&](int u) -> const ScaledEmission& { return emission(s + u); });
    if (!built_) Build();
    return WindowLogLikelihood(model_->StartFor(s), model_->transmat(), s, t,
                               split.suffix ? &suffix_[static_cast<std::size_t>(s + 1 - first_)] : nullptr,
                               split.prefix ? &prefix_[static_cast<std::size_t>(t - first_)] : nullptr, emission);
  }

 private:
  void Build() {
    prefix_.resize(static_cast<std::size_t>(span_));
    suffix_.resize(static_cast<std::size_t>(span_));
    const Eigen::Matrix4d a = model_->transmat();
    const int last = first_ + span_ - 1;
    const auto emission = [&](int u) -> const ScaledEmission& { return e_[static_cast<std::size_t>(u - first_)]; };
    int from = std::max(first_, 1);
    if (from != BlockStart(from, w_)) from = BlockEnd(from, w_) + 1;  // skip a block begun before `first`
    for (int u = from; u <= last; ++u) {
      BlockProduct& p = prefix_[static_cast<std::size_t>(u - first_)];
      if (u > from) p = prefix_[static_cast<std::size_t>(u - 1 - first_)];
      AdvancePrefix(p, u, w_, a, emission(u));
    }
    for (int end = BlockEnd(std::max(first_, 1), w_); end <= last; end += w_)
      BuildSuffixes(
          end, std::max(first_, BlockStart(end, w_)), a,
          [&](int u) -> BlockProduct& { return suffix_[static_cast<std::size_t>(u - first_)]; }, emission);
    built_ = true;
  }

  const std::vector<ScaledEmission>& e_;
  int first_, span_, w_;
  const StateEmissions* model_ = nullptr;
  bool built_ = false;
  std::vector<BlockProduct> prefix_, suffix_;
};

}  // namespace

Eigen::MatrixXd WindowClassifier::Score(const Eigen::Ref<const Eigen::MatrixXd>& features,
                                        const std::vector<int>& frames, double floor,
                                        Eigen::MatrixXd* likelihoods) const {
  const int n_cands = static_cast<int>(layout_.candidates().size());
  Eigen::MatrixXd scores(static_cast<Eigen::Index>(frames.size()), n_cands);
  if (likelihoods) likelihoods->resize(static_cast<Eigen::Index>(frames.size()), n_cands);
  if (frames.empty()) return scores;
  const int w = window_frames_;
  // Emissions are computed once per frame and shared by every window that contains it.
  const int first = std::max(0, frames.front() - w + 1);
  const int last = frames.back();
  const int span = last - first + 1;
  // Row-major once: a row of the column-major table passed as a
  // Ref<const RowVectorXd> would be copied into a temporary at every call.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = features.middleRows(first, span);
  std::vector<FrameSums> sums(static_cast<std::size_t>(span));
  for (int t = 0; t < span; ++t) sums[t] = ComputeFrameSums(layout_, rows.row(t));
  std::vector<ScaledEmission> emissions(static_cast<std::size_t>(span));
  std::vector<ScaledEmission> background_emissions(static_cast<std::size_t>(span));
  std::vector<StateEmissions::Sample> samples(static_cast<std::size_t>(span));
  // Σ of the finite shifts up to each frame, and how many were −inf: a
  // window's log-likelihood is at most its shifts' sum (window_products.h).
  std::vector<double> shift_sums(static_cast<std::size_t>(span) + 1);
  std::vector<int> impossible(static_cast<std::size_t>(span) + 1);
  SpanWindows windows(emissions, first, span, w), background_windows(background_emissions, first, span, w);
  // A window whose log-likelihood cannot exceed the paper's threshold scores
  // at most (log-likelihood − threshold), so it may be abandoned below that.
  const double likelihood_floor = pick_background_ ? model_threshold_ + std::min(0.0, floor) : floor;
  // The first frame of the window that ends at frame t (clipped at the trial start).
  const auto WindowStart = [w](int t) { return t - std::min(w, t + 1) + 1; };
  const auto hopeless = [&](double bound) { return bound + 1e-9 * (1.0 + std::abs(bound)) <= likelihood_floor; };
  std::vector<double> likelihood(frames.size());
  for (int c = 0; c < n_cands; ++c) {
    const StateEmissions& model = ModelFor(c);
    const StateEmissions* background = BackgroundFor(c);
    windows.Reset(model);
    for (int u = 0; u < span; ++u) {
      samples[u] = ReducedSample(layout_, c, feature_set_, rows.row(u), sums[u]);
      shift_sums[u + 1] = shift_sums[u] + model.ShiftBound(samples[u][0]);
    }
    // Every window of a wrong-phase candidate (GS alone rules it out) is
    // dropped by the first feature's bound, before any emission is computed:
    // it would be dropped below anyway, the scores are the same.
    bool any_window = false;
    for (std::size_t i = 0; i < frames.size() && !any_window; ++i) {
      const int t = frames[i];
      const int s = WindowStart(t);
      any_window = !hopeless(shift_sums[t - first + 1] - shift_sums[s - first]);
    }
    if (!any_window) std::fill(likelihood.begin(), likelihood.end(), -std::numeric_limits<double>::infinity());
    for (int u = 0; u < span && any_window; ++u) {
      model.Emit(samples[u], emissions[u]);
      const bool finite = std::isfinite(emissions[u].shift);
      shift_sums[u + 1] = shift_sums[u] + (finite ? emissions[u].shift : 0.0);
      impossible[u + 1] = impossible[u] + (finite ? 0 : 1);
    }
    for (std::size_t i = 0; i < frames.size() && any_window; ++i) {
      const int t = frames[i];
      const int s = WindowStart(t);
      const int lo = s - first, hi = t - first + 1;
      const double bound = shift_sums[hi] - shift_sums[lo];
      const bool drop = impossible[hi] - impossible[lo] > 0 || hopeless(bound);  // cannot reach the floor
      likelihood[i] = drop ? -std::numeric_limits<double>::infinity() : windows.LogLikelihood(s, t);
    }
    // The ratio's second pass, for the windows the paper's rule lets through.
    bool background_ready = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      double score = likelihood[i];
      if (likelihoods) (*likelihoods)(static_cast<Eigen::Index>(i), c) = score;
      if (background) {
        double b = 0.0;
        if (score > model_threshold_) {
          const int t = frames[i];
          const int s = WindowStart(t);
          if (!background_ready) {  // most candidates of the other phase never get here
            for (int u = 0; u < span; ++u) background->Emit(samples[u], background_emissions[u]);
            background_windows.Reset(*background);
            background_ready = true;
          }
          b = background_windows.LogLikelihood(s, t);
        }
        score = RatioScore(score, b, model_threshold_);
      }
      scores(static_cast<Eigen::Index>(i), c) = score;
    }
  }
  return scores;
}

Eigen::MatrixXd WindowClassifier::ScoreAll(const Eigen::Ref<const Eigen::MatrixXd>& features, double floor) const {
  std::vector<int> frames(static_cast<std::size_t>(features.rows()));
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = static_cast<int>(i);
  return Score(features, frames, floor);
}

}  // namespace intentscope::intent
