#pragma once

#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>

namespace intentscope::widgets {

/// Per-candidate log-likelihood scores of one trial and the resulting
/// predictions (SPEC §8), as computed by the intention classifier
/// (engine/intent, fed by ReplaySession). Empty until there are scores: the
/// timeline then shows only the threshold line and status(), the reason.
/// The threshold defaults to SPEC §8's 0.
class LikelihoodModel : public QObject {
  Q_OBJECT

 public:
  explicit LikelihoodModel(QObject* parent = nullptr);

  /// `candidates`: labels such as "pick a3"; `times`: frame times (s);
  /// `scores[c][i]`: log-likelihood of candidate c at frame i (−inf allowed,
  /// drawn as missing); `predicted[i]`: candidate index predicted at frame i,
  /// or −1 for no prediction. All of `times`' length.
  void setScores(QStringList candidates, std::vector<double> times, std::vector<std::vector<double>> scores,
                 std::vector<int> predicted);
  /// Drops the scores; `status` says why there are none (shown in the plot).
  void clear(const QString& status = {});
  void setThreshold(double threshold);

  bool isEmpty() const { return m_candidates.isEmpty(); }
  double threshold() const { return m_threshold; }
  const QString& status() const { return m_status; }
  const QStringList& candidates() const { return m_candidates; }
  const std::vector<double>& times() const { return m_times; }
  const std::vector<std::vector<double>>& scores() const { return m_scores; }
  const std::vector<int>& predicted() const { return m_predicted; }

 signals:
  void changed();

 private:
  double m_threshold = 0.0;
  QString m_status;
  QStringList m_candidates;
  std::vector<double> m_times;
  std::vector<std::vector<double>> m_scores;
  std::vector<int> m_predicted;
};

}  // namespace intentscope::widgets
