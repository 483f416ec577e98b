#pragma once

#include <array>
#include <memory>

#include <QObject>
#include <QString>

#include "engine/eval/comparison.h"
#include "widgets/analysis/evaluation_runner.h"
#include "widgets/common/background_job.h"

namespace intentscope::widgets {

/// One side of Analysis → Compare…: a model tested on the study's labels as
/// edited, or a cross-validation (all features, users folds) of a label set
/// with its own window and scoring rule.
struct CompareSide {
  enum class Kind { kModel, kCrossValidation };
  Kind kind = Kind::kModel;
  QString name;                                         ///< what the side is, shown in the results
  std::shared_ptr<const intent::IntentionModel> model;  ///< kModel
  study::Labels labels;                                 ///< kCrossValidation: the label set evaluated
  double windowS = intent::kDefaultWindowS;
  intent::Scoring scoring = intent::TrainingOptions{}.scoring;
};

/// What a comparison produced, and what replays a changed sample with the
/// scores that decided it: each side's model, or its report's fold models.
struct CompareResult {
  eval::Comparison comparison;
  std::array<std::shared_ptr<const intent::IntentionModel>, 2> models;
  std::array<std::shared_ptr<const eval::Report>, 2> reports;
};

/// Runs both sides of a comparison off the GUI thread (the features once,
/// from the feature cache), then eval::Compare. One run at a time; cancel()
/// stops it at the next segment, fold or EM iteration and delivers nothing.
class CompareRunner : public QObject {
  Q_OBJECT

 public:
  explicit CompareRunner(QObject* parent = nullptr);

  void run(std::shared_ptr<const study::Study> study, study::Labels labels, const EvaluationSettings& settings,
           CompareSide a, CompareSide b);
  void cancel();
  bool isBusy() const { return m_job.isBusy(); }

 signals:
  void progress(int permille, const QString& stage);
  void finished(std::shared_ptr<const intentscope::widgets::CompareResult> result);
  void failed(const QString& message);
  void cancelled();

 private:
  BackgroundJob m_job{this};  // last: cancels and joins its worker first
};

}  // namespace intentscope::widgets
