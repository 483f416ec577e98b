#include "widgets/timeline/likelihood_model.h"

namespace intentscope::widgets {

LikelihoodModel::LikelihoodModel(QObject* parent) : QObject(parent) {}

void LikelihoodModel::setScores(QStringList candidates, std::vector<double> times,
                                std::vector<std::vector<double>> scores, std::vector<int> predicted) {
  m_candidates = std::move(candidates);
  m_times = std::move(times);
  m_scores = std::move(scores);
  m_predicted = std::move(predicted);
  m_status.clear();
  emit changed();
}

void LikelihoodModel::clear(const QString& status) {
  if (m_candidates.isEmpty() && m_status == status) return;
  m_status = status;
  m_candidates.clear();
  m_times.clear();
  m_scores.clear();
  m_predicted.clear();
  emit changed();
}

void LikelihoodModel::setThreshold(double threshold) {
  if (threshold == m_threshold) return;
  m_threshold = threshold;
  emit changed();
}

}  // namespace intentscope::widgets
