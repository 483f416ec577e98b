#include "widgets/analysis/compare_runner.h"
#include "widgets/analysis/evaluation_runner.h"

#include <fmt/format.h>

#include "engine/eval/dataset.h"
#include "engine/hmm/gaussian_hmm.h"

namespace intentscope::widgets {

CompareRunner::CompareRunner(QObject* parent) : QObject(parent) {}

void CompareRunner::cancel() {
  if (m_job.cancel()) emit cancelled();
}

void CompareRunner::run(std::shared_ptr<const study::Study> study, study::Labels labels,
                        const EvaluationSettings& settings, CompareSide a, CompareSide b) {
  m_job.start([this, study, labels = std::move(labels), settings,
               sides = std::array<CompareSide, 2>{a, b}](const BackgroundJob::Context& job) mutable {
    const auto report = [&](double share, const QString& stage) {
      job.post([this, share, stage] { emit progress(static_cast<int>(1000 * share), stage); });
    };
    try {
      auto result = std::make_shared<CompareResult>();
      std::optional<eval::EvaluationData> data;  // the labels as edited, for the model sides
      std::array<eval::ComparisonSide, 2> done;
      for (int s = 0; s < 2; ++s) {
        const CompareSide& side = sides[static_cast<std::size_t>(s)];
        const QString letter = s == 0 ? QStringLiteral("A") : QStringLiteral("B");
        const double begin = 0.5 * s;
        if (side.kind == CompareSide::Kind::kModel) {
          if (!data) {
            report(begin, tr("%1: features").arg(letter));
            data = eval::CachedEvaluationData(*study, labels, settings.features, settings.featureCacheDir, {},
                                              job.cancelFlag());
            if (!data) return;  // cancelled
          }
          report(begin + 0.25, tr("%1: testing the model").arg(letter));
          done[static_cast<std::size_t>(s)] =
              eval::SideFromModel(*data, *side.model, side.name.toStdString(), job.cancelFlag());
          result->models[static_cast<std::size_t>(s)] = side.model;
        } else {
          eval::EvaluationOptions options = eval::SideRunOptions(settings.evaluation, side.windowS, side.scoring);
          options.cancel = job.cancelFlag();
          options.progress = [&](double f, const eval::EvaluationStage& stage) {
            report(begin + 0.5 * f, tr("%1: %2").arg(letter, EvaluationRunner::describe(stage)));
          };
          auto r = std::make_shared<const eval::Report>(
              eval::EvaluateStudy(*study, side.labels, options, settings.features, settings.featureCacheDir));
          done[static_cast<std::size_t>(s)] = eval::SideFromReport(*r, side.name.toStdString());
          result->reports[static_cast<std::size_t>(s)] = std::move(r);
        }
      }
      result->comparison = eval::Compare(std::move(done[0]), std::move(done[1]));
      std::shared_ptr<const CompareResult> shared = std::move(result);
      job.deliver([this, shared] { emit finished(shared); });
    } catch (const eval::Cancelled&) {
      // cancel() has said so; nothing is delivered.
    } catch (const hmm::FitCancelled&) {
    } catch (const std::exception& e) {
      const QString message = QString::fromUtf8(e.what());
      job.deliver([this, message] { emit failed(message); });
    }
  });
}

}  // namespace intentscope::widgets
