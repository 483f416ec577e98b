#include "engine/intent/training.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"
#include "engine/common/utc_time.h"
#include "engine/common/version.h"
#include "engine/intent/window_classifier.h"

namespace intentscope::intent {
namespace {

hmm::GaussianHmm Fit(std::span<const Eigen::MatrixXd> sequences, const TrainingOptions& options, int dims,
                     const char* phase, FitSummary& summary) {
  if (sequences.empty()) throw std::invalid_argument(fmt::format("no {} segments to train on", phase));
  hmm::GaussianHmm model(options.n_states, dims, hmm::CovarianceType::kFull);
  const hmm::FitResult result = model.Fit(sequences, options.fit);
  summary.sequences = static_cast<int>(sequences.size());
  summary.iterations = result.iterations;
  summary.converged = result.converged;
  summary.log_likelihood = result.log_likelihood;
  return model;
}

// Mean posterior state probability over every training frame.
Eigen::VectorXd StateOccupancy(const hmm::GaussianHmm& model, std::span<const Eigen::MatrixXd> sequences) {
  Eigen::VectorXd occupancy = Eigen::VectorXd::Zero(model.n_components());
  double frames = 0;
  for (const Eigen::MatrixXd& x : sequences) {
    const hmm::Posteriors p = model.ScoreSamples(x);
    if (!std::isfinite(p.log_likelihood)) continue;  // no posterior to count
    occupancy += p.posteriors.colwise().sum().transpose();
    frames += static_cast<double>(x.rows());
  }
  if (!(frames > 0)) return model.startprob();
  return occupancy / occupancy.sum();
}

}  // namespace

Eigen::MatrixXd RearrangedSequence(const CandidateLayout& layout, const Eigen::Ref<const Eigen::MatrixXd>& features,
                                   int first, int end, int candidate, FeatureSet set) {
  Eigen::MatrixXd x(end - first, static_cast<Eigen::Index>(Dims(set).size()));
  Eigen::RowVectorXd row(features.cols());  // contiguous: a column-major row would be copied per call
  for (int t = first; t < end; ++t) {
    row = features.row(t);
    const FrameSums sums = ComputeFrameSums(layout, row);
    x.row(t - first) = ReducedSample(layout, candidate, set, row, sums).transpose();
  }
  return x;
}

int BackgroundCandidate(int truth, int first, int end, std::size_t ordinal) {
  const int n = end - first;
  if (n < 2 || truth < first || truth >= end) return -1;
  const int step = 1 + static_cast<int>(ordinal % static_cast<std::size_t>(n - 1));
  return first + (truth - first + step) % n;
}

namespace {

// One model being trained: its fields and provenance set up front, its HMMs
// filled in by the fit jobs.
struct PendingModel {
  IntentionModel model;
  BackgroundModels background;
};

struct FitJob {
  const std::vector<Eigen::MatrixXd>* sequences;
  const char* name;
  const TrainingOptions* options;
  hmm::GaussianHmm* model;
  Eigen::VectorXd* window_start;
  FitSummary* summary;
  Eigen::Index samples = 0;
};

PendingModel Prepare(const ModelTraining& t) {
  const TrainingOptions& options = t.options;
  PendingModel pending;
  IntentionModel& model = pending.model;
  model.feature_set = options.feature_set;
  model.window_s = options.window_s;
  model.threshold = options.threshold;
  model.other_hand_as_place_target = options.other_hand_as_place_target;
  model.provenance = t.provenance;
  if (model.provenance.engine_version.empty()) model.provenance.engine_version = std::string(EngineVersion());
  if (model.provenance.created.empty()) model.provenance.created = UtcNowIso8601();
  model.scoring = options.scoring;
  return pending;
}

void AddJobs(const ModelTraining& t, PendingModel& pending, std::vector<FitJob>& jobs) {
  IntentionModel& model = pending.model;
  Provenance& p = model.provenance;
  BackgroundModels& b = pending.background;
  const TrainingOptions* o = &t.options;
  const bool ratio = t.options.scoring == Scoring::kLikelihoodRatio;
  jobs.push_back({&t.place->target, "place", o, &model.place, &model.place_window_start, &p.place});
  if (ratio)
    jobs.push_back({&t.place->background, "background place", o, &b.place, &b.place_window_start, &p.background_place});
  jobs.push_back({&t.pick->target, "pick", o, &model.pick, &model.pick_window_start, &p.pick});
  if (ratio)
    jobs.push_back({&t.pick->background, "background pick", o, &b.pick, &b.pick_window_start, &p.background_pick});
}

}  // namespace

std::vector<IntentionModel> TrainIntentionModels(std::span<const ModelTraining> models, unsigned threads) {
  std::vector<PendingModel> pending;
  pending.reserve(models.size());  // the jobs point into it
  std::vector<FitJob> jobs;
  for (const ModelTraining& t : models) {
    pending.push_back(Prepare(t));
    AddJobs(t, pending.back(), jobs);
  }
  for (FitJob& job : jobs)
    for (const Eigen::MatrixXd& x : *job.sequences) job.samples += x.rows();
  // Largest first (place segments are about twice as long as pick ones), so
  // the fits balance over the workers; stable, so equal fits keep their order.
  std::stable_sort(jobs.begin(), jobs.end(), [](const FitJob& a, const FitJob& b) { return a.samples > b.samples; });
  // The fits run side by side, each E-step on one thread: the same results
  // as one fit after another on all threads (EM and k-means do not depend on
  // the thread count), with the fits' serial parts overlapping.
  if (threads == 0) threads = DefaultThreadCount();
  const unsigned per_fit = std::max(1u, threads / static_cast<unsigned>(std::max<std::size_t>(jobs.size(), 1)));
  ParallelFor(jobs.size(), threads, [&](std::size_t i, unsigned) {
    const FitJob& job = jobs[i];
    TrainingOptions one = *job.options;
    one.fit.threads = per_fit;
    const int dims = static_cast<int>(Dims(one.feature_set).size());
    *job.model = Fit(*job.sequences, one, dims, job.name, *job.summary);
    if (one.window_start_from_occupancy) *job.window_start = StateOccupancy(*job.model, *job.sequences);
  });
  std::vector<IntentionModel> out;
  out.reserve(pending.size());
  for (PendingModel& m : pending) {
    if (m.model.scoring == Scoring::kLikelihoodRatio) m.model.background = std::move(m.background);
    out.push_back(std::move(m.model));
  }
  return out;
}

IntentionModel TrainIntentionModel(const PhaseSequences& pick, const PhaseSequences& place,
                                   const TrainingOptions& options, Provenance provenance) {
  const ModelTraining one{&pick, &place, options, std::move(provenance)};
  return std::move(TrainIntentionModels(std::span(&one, 1), options.fit.threads).front());
}

}  // namespace intentscope::intent
