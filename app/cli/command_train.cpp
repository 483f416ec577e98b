// intentscope-cli train STUDY --features SET --window S --out MODEL.json:
// fit the pick and place models on every labeled segment of the study (or of
// the chosen participants / hand) and save them as one model file, with the
// labels it learned from (--labels FILE, --labels-version V, or the study's)
// and their SHA-256 in its provenance.

#include <algorithm>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/eval/dataset.h"
#include "engine/eval/segment_training.h"
#include "engine/intent/training.h"
#include "engine/study/label_versions.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

// The defaults are the engine's (one recipe, one place); --help shows them.
const intent::TrainingOptions kTrainingDefaults;

struct TrainArgs {
  std::string study;
  std::string features{intent::ToString(kTrainingDefaults.feature_set)};
  double window = kTrainingDefaults.window_s;
  double threshold = kTrainingDefaults.threshold;
  std::string out;
  std::string labels;          ///< --labels FILE
  std::string labels_version;  ///< --labels-version V
  std::vector<std::string> participants;
  std::string hands = "both";
  unsigned threads = 0;
  std::string scoring{intent::ToString(kTrainingDefaults.scoring)};
  gaze::AoiShapes aoi_shapes = features::StudyFeaturesOptions{}.features.aoi.shapes;
  bool cache = true;
};

void Train(const TrainArgs& a) {
  const auto set = intent::ParseFeatureSet(a.features);
  if (!set) throw std::invalid_argument(fmt::format("--features: unknown feature set '{}'", a.features));
  const auto dir = ResolveStudy(a.study);
  // The labels: the file or version asked for, else the study's own (labels.csv or the default labels).
  study::LoadOptions load;
  load.threads = a.threads;
  load.read_labels = a.labels.empty() && a.labels_version.empty();
  study::LoadedStudy loaded = study::LoadStudy(dir, load);
  study::LabelsProvenance labels_provenance;
  if (!a.labels.empty()) {
    loaded.labels = study::LoadLabels(a.labels, loaded.study);
    labels_provenance = study::LabelsProvenanceOfFile(dir, a.labels);
  } else {
    if (!a.labels_version.empty()) loaded.labels = study::LoadLabelVersion(dir, a.labels_version, loaded.study);
    labels_provenance = study::LabelsProvenanceOf(dir, a.labels_version);
  }
  features::StudyFeaturesOptions fopts;
  fopts.threads = a.threads;
  fopts.features.with_tpa = intent::UsesTpa(*set);
  fopts.features.aoi.shapes = a.aoi_shapes;  // stored in the model
  std::cerr << fmt::format("computing features of {} trials…\n", loaded.study.TrialCount());
  // Relabeling changes no feature: with the cache, a retrain costs only the fits.
  features::CacheOutcome cache = features::CacheOutcome::kDisabled;
  auto data = a.cache ? eval::CachedEvaluationData(loaded.study, loaded.labels, fopts,
                                                   features::DefaultFeatureCacheDir(), {}, nullptr, &cache)
                      : eval::BuildEvaluationData(loaded.study, loaded.labels, fopts, {}, nullptr,
                                                  eval::FeatureHands::kLabeled);
  if (a.cache) std::cerr << "features: " << features::ToString(cache) << "\n";

  const std::set<std::string> chosen(a.participants.begin(), a.participants.end());
  for (const std::string& p : chosen) {
    const bool known = std::any_of(loaded.study.participants.begin(), loaded.study.participants.end(),
                                   [&](const study::Participant& q) { return q.id == p; });
    if (!known) throw std::invalid_argument(fmt::format("--participants: no participant '{}' in {}", p, dir.string()));
  }
  intent::TrainingOptions options;
  options.feature_set = *set;
  options.window_s = a.window;
  options.threshold = a.threshold;
  options.scoring = *intent::ParseScoring(a.scoring);
  options.fit.threads = a.threads;
  intent::Provenance provenance;
  provenance.hands = a.hands;
  provenance.labels = labels_provenance;
  const eval::SegmentFilter keep = [&](const eval::EvaluationData& d, const eval::SegmentFrames& s) {
    return (chosen.empty() || chosen.count(eval::ParticipantOf(d, s))) &&
           (a.hands == "both" || ToString(s.segment->hand) == a.hands);
  };
  std::cerr << "training the pick and place models…\n";
  const intent::IntentionModel model = eval::TrainOnSegments(*data, options, keep, std::move(provenance));
  intent::SaveIntentionModel(model, a.out);
  std::cout << fmt::format(
      "wrote {} ({} / {} features, window {:.2f} s; pick: {} iterations{}, place: {} iterations{})\n", a.out,
      intent::ToString(model.feature_set), Dims(model.feature_set).size(), model.window_s,
      model.provenance.pick.iterations, model.provenance.pick.converged ? ", converged" : "",
      model.provenance.place.iterations, model.provenance.place.converged ? ", converged" : "");
  const study::LabelsProvenance& l = model.provenance.labels;
  if (l.version == "default") {
    std::cout << "labels: the default labels (the study has no labels.csv)\n";
  } else {
    std::cout << fmt::format("labels: {}{} (sha256 {})\n", l.file,
                             l.version.empty() ? "" : fmt::format(", version {}", l.version), l.sha256.substr(0, 12));
  }
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train the pick and place models on a study's labeled segments");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("--features", args->features, "Feature set: all, aoi+gs, tpa+gs, aoi+tpa")
      ->check(CLI::IsMember({"all", "aoi+gs", "tpa+gs", "aoi+tpa"}));
  cmd->add_option("--window", args->window, "Scoring window Δt in seconds (stored in the model)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threshold", args->threshold, "Log-likelihood threshold (stored in the model)");
  cmd->add_option("--out", args->out, "Model file to write (JSON)")->required();
  cmd->add_flag("!--no-cache", args->cache,
                "Compute the features without the feature cache (default: read or write it under "
                "$XDG_CACHE_HOME/intentscope/features; docs/FORMAT.md \"Feature cache\")");
  auto* labels = cmd->add_option("--labels", args->labels,
                                 "Labels CSV to train on (default: the study's labels.csv, or its default labels if "
                                 "it has none)");
  cmd->add_option("--labels-version", args->labels_version, "Train on the label version STUDY/labels/V.csv")
      ->excludes(labels);
  cmd->add_option("--participants", args->participants, "Train only on these participants (default: all)")
      ->delimiter(',');
  cmd->add_option("--hands", args->hands, "Train only on this hand's segments: both, left, right")
      ->check(CLI::IsMember({"both", "left", "right"}));
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--scoring", args->scoring,
                  "How windows are scored: likelihood-ratio (against the not-the-target models) or likelihood "
                  "(the paper's rule; docs/INTENT.md)")
      ->check(CLI::IsMember({"likelihood-ratio", "likelihood"}));
  AddAoiShapesOption(cmd, args->aoi_shapes, "; stored in the model");
  cmd->callback([args] { Train(*args); });
}

}  // namespace intentscope::cli
