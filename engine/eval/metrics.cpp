#include "engine/eval/metrics.h"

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

}  // namespace intentscope::eval
