// intentscope-cli predict STUDY --model MODEL.json --out PRED.csv: per frame
// and hand, every candidate's window log-likelihood, the prediction (or
// none) and the bimanual intention (docs/FORMAT.md, "Prediction CSV").

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/common/atomic_file.h"
#include "engine/common/parallel_for.h"
#include "engine/eval/dataset.h"
#include "engine/intent/trial_decision.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

struct PredictArgs {
  std::string study;
  std::string model;
  std::string out;
  unsigned threads = 0;
};

// -inf is an impossible window; a NaN would be an engine bug, and is never written as a score.
std::string Score(double v) {
  if (std::isnan(v)) throw std::logic_error("predict: a window score is NaN (an engine bug: please report it)");
  return std::isfinite(v) ? fmt::format("{:.4f}", v) : (v > 0 ? "inf" : "-inf");
}

void Predict(const PredictArgs& a) {
  const intent::IntentionModel model = intent::LoadIntentionModel(a.model);
  const auto dir = ResolveStudy(a.study);
  const study::LoadedStudy loaded = study::LoadStudy(dir, {a.threads});
  features::StudyFeaturesOptions fopts;
  fopts.threads = a.threads;
  fopts.features.with_tpa = intent::UsesTpa(model.feature_set);
  fopts.features.aoi.shapes = model.aoi_shapes;  // the AOIs the model was trained on
  auto data = eval::BuildEvaluationData(loaded.study, loaded.labels, fopts);
  const scene::Scene& scene = loaded.study.scene;

  std::array<intent::WindowClassifier, 2> classifiers = {
      intent::WindowClassifier(
          model, intent::CandidateLayout::Create(scene, Hand::kLeft, data->columns, model.other_hand_as_place_target),
          loaded.study.frame_rate),
      intent::WindowClassifier(
          model, intent::CandidateLayout::Create(scene, Hand::kRight, data->columns, model.other_hand_as_place_target),
          loaded.study.frame_rate)};
  // Header: the right hand's candidates name the columns; the other hand's
  // gripper is "other_hand" so both hands share one column set.
  std::string header = "trial,time,hand";
  for (const auto& c : classifiers[Index(Hand::kRight)].layout().candidates())
    header += ",score_" + (c.id.rfind("hand_", 0) == 0 ? std::string("other_hand") : c.id);
  header += ",prediction,phase,bimanual,bimanual_target,bimanual_from,bimanual_to,window_full\n";
  // Frames before this one have a window clipped at the trial start.
  const int window_frames = classifiers[0].window_frames();

  std::vector<std::string> chunks(data->trials.size());
  ParallelFor(data->trials.size(), a.threads, [&](std::size_t i, unsigned) {
    const eval::TrialFeatures& tf = data->trials[i];
    const study::Trial& trial = *tf.trial;
    // The engine's one decision path (the evaluation and the desktop tool use it too).
    const intent::BimanualDecisions decided = intent::DecideBimanualTrial(trial, {&classifiers[0], &classifiers[1]},
                                                                          {&tf.features[0], &tf.features[1]}, scene);
    std::string& out = chunks[i];
    for (std::size_t t = 0; t < trial.FrameCount(); ++t) {
      const intent::BimanualIntention& b = decided.bimanual[t];
      const std::string bimanual =
          fmt::format("{},{},{},{}", intent::ToString(b.kind), b.target, b.from ? std::string(ToString(*b.from)) : "",
                      b.to ? std::string(ToString(*b.to)) : "");
      for (Hand h : kBothHands) {
        const intent::FrameDecisions& d = decided.hands[Index(h)];
        out += fmt::format("{},{:.6f},{}", trial.info.id, trial.time[t], ToString(h));
        const auto row = d.scores.row(static_cast<Eigen::Index>(t));
        for (Eigen::Index c = 0; c < row.size(); ++c) {
          out += ',';
          out += Score(row[c]);
        }
        const intent::HandIntention hi = intent::IntentionOf(classifiers[Index(h)].layout(), d.predicted[t]);
        out += fmt::format(",{},{},{},{}\n", hi.target, hi.has_prediction() ? study::ToString(hi.phase) : "", bimanual,
                           static_cast<int>(t) + 1 >= window_frames ? 1 : 0);
      }
    }
  });
  std::string csv = header;
  for (const std::string& c : chunks) csv += c;
  WriteFileAtomically(a.out, csv);
  std::cout << fmt::format("wrote {} ({} trials)\n", a.out, data->trials.size());
}

}  // namespace

void AddPredictCommand(CLI::App& app) {
  auto args = std::make_shared<PredictArgs>();
  CLI::App* cmd = app.add_subcommand("predict", "Score every frame of a study with a trained model");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("--model", args->model, "Model file from 'train'")->required();
  cmd->add_option("--out", args->out, "Prediction CSV to write")->required();
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)");
  cmd->callback([args] { Predict(*args); });
}

}  // namespace intentscope::cli
