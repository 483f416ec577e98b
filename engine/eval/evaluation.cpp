#include "engine/eval/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "engine/common/parallel_for.h"
#include "engine/eval/folds.h"
#include "engine/eval/metrics.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/fixation_baseline.h"
#include "engine/intent/trial_decision.h"

namespace intentscope::eval {
namespace {

EvaluationStage StageOf(EvaluationStage::Kind kind) {
  EvaluationStage stage;
  stage.kind = kind;
  return stage;
}
EvaluationStage WindowStage(double window_s) {
  EvaluationStage stage = StageOf(EvaluationStage::Kind::kWindow);
  stage.window_s = window_s;
  return stage;
}
EvaluationStage FeatureStage(std::size_t done, std::size_t total) {
  EvaluationStage stage = StageOf(EvaluationStage::Kind::kFeatures);
  stage.done = done;
  stage.total = total;
  return stage;
}

using intent::CandidateLayout;
using intent::FeatureSet;
using intent::IntentionModel;
using intent::WindowClassifier;
using study::Phase;

using TestResult = RuleOutcome;
// One test's results under both rules, [RuleIndex(scoring)] (the evaluation's
// models are likelihood-ratio models, so both are always there).
using RuleTests = std::array<TestResult, 2>;

RuleTests EmptyRuleTests(int classes) { return {TestResult(classes), TestResult(classes)}; }

class Evaluation {
 public:
  Evaluation(const EvaluationData& data, const EvaluationOptions& options) : data_(data), options_(options) {
    const scene::Scene& scene = data.study->scene;
    for (Hand h : kBothHands)
      layouts_[Index(h)] = CandidateLayout::Create(scene, h, data.columns, options.training.other_hand_as_place_target);
    classes_ = static_cast<int>(layouts_[0].candidates().size());
    for (const auto& t : data.trials) participants_.insert(t.trial->info.participant);
    frame_rate_ = data.study->frame_rate;
  }

  Report Run();

 private:
  void CheckCancel() const {
    if (options_.cancel && options_.cancel->load()) throw Cancelled();
  }
  // `units` of the total done; 0 only names the stage now running.
  void Progress(const EvaluationStage& stage, double units = 1.0) {
    done_ += units;
    if (options_.progress) options_.progress(std::min(1.0, done_ / total_), stage);
  }
  const Eigen::MatrixXd& FeaturesOf(const SegmentFrames& s) const {
    return data_.trials[static_cast<std::size_t>(s.trial)].features[Index(s.segment->hand)];
  }
  std::optional<int> TruthOf(const SegmentFrames& s) const {
    return layouts_[Index(s.segment->hand)].Find(s.segment->target, s.segment->phase);
  }

  std::vector<IntentionModel> TrainFolds(FeatureSet set, const std::vector<Fold>& folds);
  RuleTests Test(const IntentionModel& model, const Fold& fold, int window_frames, int stride, bool earliness,
                 bool outcomes);
  TestResult TestBaseline(int window_frames);
  HandoverDetection DetectHandovers(const std::vector<IntentionModel>& models, const std::vector<Fold>& folds);
  AblationRow Row(FeatureSet set, bool users, const TestResult& pooled) const;
  void KeepSamples(const std::vector<ScoredOutcome>& outcomes, Report& report) const;

  const EvaluationData& data_;
  const EvaluationOptions& options_;
  std::array<CandidateLayout, 2> layouts_;
  int classes_ = 0;
  std::set<std::string> participants_;
  double frame_rate_ = 120;
  double done_ = 0;
  double total_ = 1;
};

std::vector<IntentionModel> Evaluation::TrainFolds(FeatureSet set, const std::vector<Fold>& folds) {
  intent::TrainingOptions training = options_.training;
  training.feature_set = set;
  // Background models too, whatever the asked rule: the likelihood rule
  // decides from the same target models (trial_decision.h).
  training.scoring = intent::Scoring::kLikelihoodRatio;
  training.fit.threads = options_.threads;
  training.fit.cancel = options_.cancel;
  std::vector<SegmentSequences> sequences;
  sequences.reserve(folds.size());  // `models` point into it
  std::vector<SegmentTraining> models;
  for (const Fold& fold : folds) {
    CheckCancel();
    try {
      sequences.push_back(RearrangeSegments(data_, training, [&](const EvaluationData& data, const SegmentFrames& s) {
        return fold.Trains(eval::ParticipantOf(data, s), s.segment->hand);
      }));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("fold {}: {}", fold.name, e.what()));
    }
    intent::Provenance provenance;
    if (fold.train_hand) provenance.hands = std::string(ToString(*fold.train_hand));
    models.push_back({&sequences.back(), training, std::move(provenance)});
  }
  try {
    // All folds' fits in one pool: a fold's fits end unevenly, and the next
    // fold's fill the gap (one fold at a time left a core idle ≈ 0.3 s per fold).
    return TrainOnSequences(data_, models, options_.threads);
  } catch (const hmm::FitCancelled&) {
    throw Cancelled();
  }
}

RuleTests Evaluation::Test(const IntentionModel& model, const Fold& fold, int window_frames, int stride, bool earliness,
                           bool outcomes) {
  ModelTestOptions o;
  o.window_frames = window_frames;
  o.stride = stride;
  o.earliness = earliness;
  o.outcomes = outcomes;
  o.threads = options_.threads;
  o.cancel = options_.cancel;
  RuleOutcomes r = TestModel(data_, model, fold, o);
  return {std::move(*r[0]), std::move(*r[1])};
}

TestResult Evaluation::TestBaseline(int window_frames) {
  const unsigned workers = options_.threads == 0 ? DefaultThreadCount() : options_.threads;
  std::vector<TestResult> partial(workers, TestResult(classes_));
  ParallelFor(data_.segments.size(), workers, [&](std::size_t i, unsigned worker) {
    CheckCancel();
    const SegmentFrames& s = data_.segments[i];
    const auto truth = TruthOf(s);
    if (!truth) return;
    const Eigen::MatrixXd& features = FeaturesOf(s);
    const int first = std::max(0, s.first - window_frames + 1);
    const std::vector<int> predicted = intent::FixationBaseline(
        layouts_[Index(s.segment->hand)], features.middleRows(first, s.end - first), window_frames);
    // Frames before the segment only fill the window; FixationBaseline's
    // window starts at `first`, which equals the trial-start clipping when first == 0.
    for (int t = s.first; t < s.end; ++t) partial[worker].confusion.Add(*truth, predicted[t - first]);
  });
  TestResult total(classes_);
  for (const TestResult& p : partial) total.Merge(p);
  return total;
}

HandoverDetection Evaluation::DetectHandovers(const std::vector<IntentionModel>& models,
                                              const std::vector<Fold>& folds) {
  struct Job {
    std::size_t trial;
    const IntentionModel* model;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < data_.trials.size(); ++i) {
    const study::Trial& t = *data_.trials[i].trial;
    if (t.info.block != study::BlockType::kHandoverRightToLeft &&
        t.info.block != study::BlockType::kHandoverLeftToRight)
      continue;
    for (std::size_t f = 0; f < folds.size(); ++f)
      if (folds[f].Tests(t.info.participant, Hand::kLeft)) jobs.push_back({i, &models[f]});
  }
  // The asked rule decides; a likelihood-rule classifier is the same target
  // models without their background.
  std::vector<IntentionModel> rule_models;
  for (const IntentionModel& m : models)
    rule_models.push_back(options_.training.scoring == intent::Scoring::kLikelihood ? intent::WithoutBackground(m) : m);
  std::vector<double> lead(jobs.size(), -1.0);
  ParallelFor(jobs.size(), options_.threads, [&](std::size_t j, unsigned) {
    CheckCancel();
    const TrialFeatures& tf = data_.trials[jobs[j].trial];
    const study::Trial& trial = *tf.trial;
    if (!tf.HasFeatures(Hand::kLeft) || !tf.HasFeatures(Hand::kRight)) return;
    const Hand giver = study::PickingHand(trial.info.block);
    const Hand receiver = Other(giver);
    // The transfer: the giver's release after the receiver has grasped.
    std::optional<std::size_t> transfer;
    for (std::size_t t = 1; t < trial.FrameCount(); ++t)
      if (trial.hand(giver, t - 1).trigger && !trial.hand(giver, t).trigger && trial.hand(receiver, t).trigger) {
        transfer = t;
        break;
      }
    if (!transfer) return;
    const IntentionModel& model = rule_models[static_cast<std::size_t>(jobs[j].model - models.data())];
    const WindowClassifier left(model, layouts_[Index(Hand::kLeft)], frame_rate_);
    const WindowClassifier right(model, layouts_[Index(Hand::kRight)], frame_rate_);
    const intent::BimanualDecisions decided =
        intent::DecideBimanualTrial(trial, {&left, &right}, {&tf.features[0], &tf.features[1]}, data_.study->scene);
    for (std::size_t t = 0; t <= *transfer && t < decided.bimanual.size(); ++t) {
      const intent::BimanualIntention& b = decided.bimanual[t];
      if (b.kind == intent::BimanualKind::kHandOver && b.from == giver && b.to == receiver) {
        lead[j] = trial.time[*transfer] - trial.time[t];
        return;
      }
    }
  });
  HandoverDetection out;
  out.trials = static_cast<int>(jobs.size());
  for (double l : lead)
    if (l >= 0) out.lead_s.push_back(l);
  out.detected = static_cast<int>(out.lead_s.size());
  out.rate = out.trials == 0 ? 0.0 : static_cast<double>(out.detected) / out.trials;
  if (!out.lead_s.empty()) {
    std::vector<double> sorted = out.lead_s;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    out.median_lead_s = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  }
  return out;
}

AblationRow Evaluation::Row(FeatureSet set, bool users, const TestResult& pooled) const {
  AblationRow row;
  row.features = set;
  row.validation = users ? "users" : "hands";
  row.f1 = pooled.confusion.MacroF1().value_or(0.0);
  row.predictability = pooled.confusion.MacroPredictability().value_or(0.0);
  row.pick_place_confusions = pooled.pick_place_confusions;
  for (int c = 0; c < classes_; ++c) {
    // Only true classes count in the macro F1 (SPEC §9), so only they get one here.
    const bool truth = pooled.confusion.totals()[c] > 0;
    row.class_f1.push_back(truth ? pooled.confusion.F1(c) : std::nullopt);
    row.class_predictability.push_back(pooled.confusion.Predictability(c));
  }
  row.confusion_counts = pooled.confusion.counts();
  return row;
}

void Evaluation::KeepSamples(const std::vector<ScoredOutcome>& outcomes, Report& report) const {
  report.trial_ids.clear();
  for (const TrialFeatures& t : data_.trials) report.trial_ids.push_back(t.trial->info.id);
  report.samples = SamplesOf(data_, outcomes);
}

std::vector<EarlinessPoint> ToEarliness(const EarlinessCounts& c) {
  std::vector<EarlinessPoint> out;
  for (int k = 0; k < kEarlinessSteps; ++k) {
    EarlinessPoint p;
    p.offset_s = -0.1 * (kEarlinessSteps - 1 - k);
    p.samples = static_cast<int>(c.samples[k]);
    p.predictability = c.samples[k] > 0 ? c.predicted[k] / c.samples[k] : 0.0;
    p.accuracy = c.predicted[k] > 0 ? c.correct[k] / c.predicted[k] : 0.0;
    out.push_back(p);
  }
  return out;
}

Report Evaluation::Run() {
  const auto started = std::chrono::steady_clock::now();
  const std::vector<std::string> participants(participants_.begin(), participants_.end());
  const std::vector<Fold> user_folds = UserFolds(participants, options_.user_folds, options_.seed);
  const std::vector<Fold> hand_folds = HandFolds();
  const int base_window = intent::WindowFrames(options_.training.window_s, frame_rate_);
  // The ablation's runs: the asked sets and validations, and always all × users.
  std::vector<std::pair<FeatureSet, bool>> runs;  // (set, users)
  for (FeatureSet set : intent::kAllFeatureSets) {
    const bool asked_set =
        std::find(options_.feature_sets.begin(), options_.feature_sets.end(), set) != options_.feature_sets.end();
    if ((asked_set && options_.users_validation) || set == FeatureSet::kAll) runs.push_back({set, true});
    if (asked_set && options_.hands_validation) runs.push_back({set, false});
  }
  double units = static_cast<double>(options_.window_sweep_s.size() + 2);
  for (const auto& [set, users] : runs) units += static_cast<double>((users ? user_folds : hand_folds).size());
  total_ = units;

  Report report;
  report.study = data_.study->name;
  report.participants = static_cast<int>(participants.size());
  report.trials = static_cast<int>(data_.trials.size());
  report.segments = static_cast<int>(data_.segments.size());
  report.seed = options_.seed;
  report.window_s = options_.training.window_s;
  report.threshold = options_.training.threshold;
  report.scoring = options_.training.scoring;
  report.aoi_shapes = data_.aoi_shapes;
  report.class_labels = ClassLabels(data_, options_.training.other_hand_as_place_target);
  report.class_colors = ClassColors(*data_.study, report.class_labels);

  const int asked = RuleIndex(options_.training.scoring);
  for (int rule = 0; rule < 2; ++rule)
    report.rules[rule].scoring = rule == 0 ? intent::Scoring::kLikelihood : intent::Scoring::kLikelihoodRatio;
  std::vector<IntentionModel> all_user_models;
  RuleTests main_pooled = EmptyRuleTests(classes_);  // all features, users CV
  for (const auto& [set, users] : runs) {
    {
      const std::vector<Fold>* folds = users ? &user_folds : &hand_folds;
      const bool main_run = users && set == FeatureSet::kAll;
      RuleTests pooled = EmptyRuleTests(classes_);
      std::vector<ConfusionMatrix> per_fold;  // the asked rule's
      // A fold is one unit of progress: about 3/4 training, 1/4 testing.
      EvaluationStage stage = StageOf(EvaluationStage::Kind::kTraining);
      stage.total = folds->size();
      stage.features = set;
      stage.users = users;
      Progress(stage, 0.0);
      std::vector<IntentionModel> models = TrainFolds(set, *folds);
      stage.kind = EvaluationStage::Kind::kTesting;
      Progress(stage, 0.75 * static_cast<double>(folds->size()));
      stage.kind = EvaluationStage::Kind::kFold;
      for (std::size_t f = 0; f < folds->size(); ++f) {
        CheckCancel();
        RuleTests r = Test(models[f], (*folds)[f], base_window, 1, main_run, main_run);
        per_fold.push_back(r[asked].confusion);
        for (int rule = 0; rule < 2; ++rule) pooled[rule].Merge(r[rule]);
        stage.fold = (*folds)[f].name;
        stage.done = f + 1;
        Progress(stage, 0.25);
      }
      for (int rule = 0; rule < 2; ++rule) report.rules[rule].ablation.push_back(Row(set, users, pooled[rule]));
      if (!main_run) continue;
      all_user_models = std::move(models);
      const TestResult& lead = pooled[asked];
      report.confusion_counts = lead.confusion.counts();
      report.confusion = lead.confusion.RowNormalized();
      report.earliness_pick = ToEarliness(lead.earliness[0]);
      report.earliness_place = ToEarliness(lead.earliness[1]);
      for (int c = 0; c < classes_; ++c) {
        ClassScores cs;
        cs.label = report.class_labels[static_cast<std::size_t>(c)];
        for (const ConfusionMatrix& m : per_fold) {
          if (auto f = m.F1(c)) cs.f1_per_fold.push_back(*f);
          if (auto p = m.Predictability(c)) cs.predictability_per_fold.push_back(*p);
        }
        report.per_class.push_back(std::move(cs));
      }
      if (options_.keep_samples) {
        KeepSamples(pooled[asked].outcomes, report);
        for (const IntentionModel& m : all_user_models)
          report.fold_models.push_back(
              options_.training.scoring == intent::Scoring::kLikelihood ? intent::WithoutBackground(m) : m);
        for (const Fold& fold : *folds) report.fold_test_participants.push_back(fold.test_participants);
      }
      main_pooled = std::move(pooled);
    }
  }

  for (double w : options_.window_sweep_s) {
    const int frames = intent::WindowFrames(w, frame_rate_);
    if (frames == base_window) {  // the models' own window: the ablation's all/users row, every frame
      const auto main_row = *std::find_if(
          report.ablation().begin(), report.ablation().end(),
          [](const AblationRow& row) { return row.features == FeatureSet::kAll && row.validation == "users"; });
      report.window_sweep.push_back({w, main_row.f1, main_row.predictability});
      Progress(WindowStage(w));
      continue;
    }
    TestResult pooled(classes_);
    for (std::size_t f = 0; f < user_folds.size(); ++f)
      pooled.Merge(
          Test(all_user_models[f], user_folds[f], frames, std::max(1, options_.sweep_stride), false, false)[asked]);
    report.window_sweep.push_back(
        {w, pooled.confusion.MacroF1().value_or(0.0), pooled.confusion.MacroPredictability().value_or(0.0)});
    Progress(WindowStage(w));
  }

  const TestResult baseline = TestBaseline(base_window);
  for (int rule = 0; rule < 2; ++rule) {
    BaselineComparison& b = report.rules[rule].baseline;
    b.f1 = baseline.confusion.MacroF1().value_or(0.0);
    b.predictability = baseline.confusion.MacroPredictability().value_or(0.0);
    b.matched = RaiseThresholdToPredictability(main_pooled[rule].outcomes, classes_, main_pooled[rule].threshold,
                                               b.predictability);
  }
  Progress(StageOf(EvaluationStage::Kind::kBaseline));

  report.handover = DetectHandovers(all_user_models, user_folds);
  Progress(StageOf(EvaluationStage::Kind::kHandover));
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace

std::vector<int> ConfusionRows(const Report& report) {
  std::vector<int> rows;
  for (std::size_t c = 0; c < report.per_class.size(); ++c)
    if (!report.per_class[c].predictability_per_fold.empty()) rows.push_back(static_cast<int>(c));
  return rows;
}

std::string Describe(const EvaluationStage& stage) {
  const std::string run = fmt::format("{} / {}", ToString(stage.features), stage.users ? "users" : "hands");
  switch (stage.kind) {
    case EvaluationStage::Kind::kFeatures:
      return fmt::format("features {}/{}", stage.done, stage.total);
    case EvaluationStage::Kind::kTraining:
      return fmt::format("{}: training {} folds", run, stage.total);
    case EvaluationStage::Kind::kTesting:
      return fmt::format("{}: testing", run);
    case EvaluationStage::Kind::kFold:
      return fmt::format("{}: fold {} of {} ({})", run, stage.done, stage.total, stage.fold);
    case EvaluationStage::Kind::kWindow:
      return fmt::format("window {:.2f} s", stage.window_s);
    case EvaluationStage::Kind::kBaseline:
      return "fixation baseline";
    case EvaluationStage::Kind::kHandover:
      return "hand-over detection";
  }
  return {};
}

Report Evaluate(const EvaluationData& data, const EvaluationOptions& options) {
  return Evaluation(data, options).Run();
}

namespace {

// The features take about the first fifth of a run's progress, then Evaluate
// the rest: `makeData(onFeatures)` gives the data (nullopt: cancelled).
template <class MakeData>
Report EvaluateAfterFeatures(const EvaluationOptions& options, const MakeData& makeData) {
  constexpr double kFeatureShare = 0.2;
  const auto progress = [&](double fraction, const EvaluationStage& stage) {
    if (options.progress) options.progress(fraction, stage);
  };
  const features::ProgressCallback onFeatures = [&](std::size_t done, std::size_t total) {
    progress(kFeatureShare * static_cast<double>(done) / static_cast<double>(total), FeatureStage(done, total));
  };
  std::optional<EvaluationData> data = makeData(onFeatures);
  if (!data) throw Cancelled();
  EvaluationOptions rest = options;
  rest.progress = [&](double f, const EvaluationStage& stage) {
    progress(kFeatureShare + (1 - kFeatureShare) * f, stage);
  };
  return Evaluate(*data, rest);
}

}  // namespace

Report EvaluateStudy(const study::Study& study, study::Labels labels, const EvaluationOptions& options,
                     const features::StudyFeaturesOptions& features, const std::filesystem::path& featureCacheDir) {
  return EvaluateAfterFeatures(options, [&](const features::ProgressCallback& onFeatures) {
    return featureCacheDir.empty()
               ? BuildEvaluationData(study, std::move(labels), features, onFeatures, options.cancel,
                                     FeatureHands::kLabeled)
               : CachedEvaluationData(study, std::move(labels), features, featureCacheDir, onFeatures, options.cancel);
  });
}

Report EvaluateStudy(const study::Study& study, study::Labels labels, const EvaluationOptions& options,
                     const features::StudyFeaturesOptions& features, const std::filesystem::path& featureCacheDir,
                     std::shared_ptr<const features::StudyFeatureTables>& tables) {
  return EvaluateAfterFeatures(
      options, [&](const features::ProgressCallback& onFeatures) -> std::optional<EvaluationData> {
        if (!tables)
          tables = features::LoadOrComputeStudyFeatures(study, features, featureCacheDir, onFeatures, options.cancel);
        if (!tables) return std::nullopt;
        return EvaluationDataFromTables(study, std::move(labels), *tables, features.features.aoi.shapes);
      });
}

}  // namespace intentscope::eval
