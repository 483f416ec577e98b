#include "widgets/timeline/likelihood_model.h"

namespace intentscope::widgets {

LikelihoodModel::LikelihoodModel(QObject* parent) : QObject(parent) {}

void LikelihoodModel::setScores(QStringList candidates, std::vector<double> times,
                                std::vector<std::vector<double>> scores,
                                std::vector<int> predicted) {
  m_candidates = std::move(candidates);
  m_times = std::move(times);
  m_scores = std::move(scores);
  m_predicted = std::move(predicted);
  emit changed();
}

void LikelihoodModel::clear() {
  m_candidates.clear();
  m_times.clear();
  m_scores.clear();
  m_predicted.clear();
  emit changed();
}

void LikelihoodModel::setThreshold(double threshold) {
  m_threshold = threshold;
  emit changed();
}

}  // namespace intentscope::widgets
