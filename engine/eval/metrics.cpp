#include "engine/eval/metrics.h"

#include <algorithm>
#include <cassert>

namespace intentscope::eval {

ConfusionMatrix::ConfusionMatrix(int classes)
    : counts_(Eigen::MatrixXd::Zero(classes, classes)), totals_(Eigen::VectorXd::Zero(classes)) {}

void ConfusionMatrix::Add(int truth, int predicted) {
  assert(truth >= 0 && truth < classes());
  totals_[truth] += 1;
  if (predicted != kNoPrediction) counts_(truth, predicted) += 1;
}

void ConfusionMatrix::Merge(const ConfusionMatrix& other) {
  assert(other.classes() == classes());
  counts_ += other.counts_;
  totals_ += other.totals_;
}

std::optional<double> ConfusionMatrix::F1(int c) const {
  const double tp = counts_(c, c);
  const double predicted_as = counts_.col(c).sum();
  const double truly_predicted = counts_.row(c).sum();
  if (predicted_as == 0 && truly_predicted == 0) return std::nullopt;
  // 2PR/(P+R) = 2TP / (predicted_as + truly_predicted): defined whenever either is non-zero.
  return 2.0 * tp / (predicted_as + truly_predicted);
}

std::optional<double> ConfusionMatrix::MacroF1() const {
  double sum = 0;
  int n = 0;
  for (int c = 0; c < classes(); ++c) {
    if (totals_[c] == 0) continue;
    if (auto f = F1(c)) {
      sum += *f;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<double> ConfusionMatrix::Predictability(int c) const {
  if (totals_[c] == 0) return std::nullopt;
  return counts_.row(c).sum() / totals_[c];
}

std::optional<double> ConfusionMatrix::MacroPredictability() const {
  double sum = 0;
  int n = 0;
  for (int c = 0; c < classes(); ++c)
    if (auto p = Predictability(c)) {
      sum += *p;
      ++n;
    }
  if (n == 0) return std::nullopt;
  return sum / n;
}

double ConfusionMatrix::OverallPredictability() const {
  const double total = totals_.sum();
  return total == 0 ? 0.0 : counts_.sum() / total;
}

std::optional<double> ConfusionMatrix::Accuracy() const {
  const double predicted = counts_.sum();
  if (predicted == 0) return std::nullopt;
  return counts_.trace() / predicted;
}

Eigen::MatrixXd ConfusionMatrix::RowNormalized() const {
  Eigen::MatrixXd out = counts_;
  for (int r = 0; r < classes(); ++r) {
    const double s = out.row(r).sum();
    if (s > 0) out.row(r) /= s;
  }
  return out;
}

CurvePoint RaiseThresholdToPredictability(const std::vector<ScoredOutcome>& outcomes, int classes, double threshold,
                                          double target) {
  Eigen::VectorXd totals = Eigen::VectorXd::Zero(classes);
  for (const ScoredOutcome& o : outcomes) totals[o.truth] += 1;
  const double true_classes = static_cast<double>((totals.array() > 0).count());
  std::vector<const ScoredOutcome*> predicted;
  double predictability = 0;  // macro, updated as samples drop out
  for (const ScoredOutcome& o : outcomes)
    if (o.predicted != kNoPrediction) {
      predicted.push_back(&o);
      predictability += 1.0 / (true_classes * totals[o.truth]);
    }
  std::sort(predicted.begin(), predicted.end(),
            [](const ScoredOutcome* a, const ScoredOutcome* b) { return a->score < b->score; });
  CurvePoint point;
  point.threshold = threshold;
  std::size_t dropped = 0;
  if (predictability > target) {
    // Raise the threshold to each distinct winning score in turn: the
    // samples that scored it drop out together.
    while (dropped < predicted.size() && predictability > target) {
      const double score = predicted[dropped]->score;
      for (; dropped < predicted.size() && predicted[dropped]->score == score; ++dropped)
        predictability -= 1.0 / (true_classes * totals[predicted[dropped]->truth]);
      point.threshold = score;
    }
    point.reached = true;
  }
  ConfusionMatrix m(classes);
  for (const ScoredOutcome& o : outcomes)
    if (o.predicted == kNoPrediction) m.Add(o.truth, kNoPrediction);
  for (std::size_t i = dropped; i < predicted.size(); ++i) m.Add(predicted[i]->truth, predicted[i]->predicted);
  for (std::size_t i = 0; i < dropped; ++i) m.Add(predicted[i]->truth, kNoPrediction);
  point.f1 = m.MacroF1().value_or(0.0);
  point.predictability = m.MacroPredictability().value_or(0.0);
  return point;
}

}  // namespace intentscope::eval
