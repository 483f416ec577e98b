// intentscope-cli predict STUDY --model MODEL.json --out PRED.csv: per frame
// and hand, every candidate's window log-likelihood, the prediction (or
// none) and the bimanual intention (docs/FORMAT.md, "Prediction CSV").

#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/common/atomic_file.h"
#include "engine/common/parallel_for.h"
#include "engine/eval/dataset.h"
#include "engine/intent/bimanual.h"
#include "engine/features/held_object.h"
#include "engine/intent/window_classifier.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

struct PredictArgs {
  std::string study;
  std::string model;
  std::string out;
  unsigned threads = 0;
};

std::string Score(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : (v > 0 ? "inf" : "-inf"); }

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
      intent::WindowClassifier(model, intent::CandidateLayout::Create(scene, Hand::kLeft, data->columns,
                                                                      model.other_hand_as_place_target),
                               loaded.study.frame_rate),
      intent::WindowClassifier(model, intent::CandidateLayout::Create(scene, Hand::kRight, data->columns,
                                                                      model.other_hand_as_place_target),
                               loaded.study.frame_rate)};
  std::array<std::string, 2> gripper_id;
  for (Hand h : kBothHands)
    if (auto g = scene.HandIndex(h)) gripper_id[Index(h)] = scene.object(*g).id;

  // Header: the right hand's candidates name the columns; the other hand's
  // gripper is "other_hand" so both hands share one column set.
  std::string header = "trial,time,hand";
  for (const auto& c : classifiers[Index(Hand::kRight)].layout().candidates())
    header += ",score_" + (c.id.rfind("hand_", 0) == 0 ? std::string("other_hand") : c.id);
  header += ",prediction,phase,bimanual,bimanual_target,bimanual_from,bimanual_to\n";

  std::vector<std::string> chunks(data->trials.size());
  ParallelFor(data->trials.size(), a.threads, [&](std::size_t i, unsigned) {
    const eval::TrialFeatures& tf = data->trials[i];
    const study::Trial& trial = *tf.trial;
    std::array<Eigen::MatrixXd, 2> scores;
    for (Hand h : kBothHands) scores[Index(h)] = classifiers[Index(h)].ScoreAll(tf.features[Index(h)]);
    const auto held = features::HeldObjects(trial);
    std::string& out = chunks[i];
    for (std::size_t t = 0; t < trial.FrameCount(); ++t) {
      std::array<intent::HandIntention, 2> intentions;
      std::array<std::string, 2> held_ids;
      for (Hand h : kBothHands) {
        const auto& layout = classifiers[Index(h)].layout();
        const int c = intent::Predict(scores[Index(h)].row(static_cast<Eigen::Index>(t)).transpose(), model.threshold);
        if (c != intent::kNoCandidate) intentions[Index(h)] = {layout.candidates()[c].phase, layout.candidates()[c].id};
        if (held[t][Index(h)] >= 0) held_ids[Index(h)] = trial.object_ids[static_cast<std::size_t>(held[t][Index(h)])];
      }
      const intent::BimanualIntention b = intent::CombineHands(intentions, held_ids, gripper_id);
      const std::string bimanual = fmt::format(
          "{},{},{},{}", intent::ToString(b.kind), b.target, b.from ? std::string(ToString(*b.from)) : "",
          b.to ? std::string(ToString(*b.to)) : "");
      for (Hand h : kBothHands) {
        out += fmt::format("{},{:.6f},{}", trial.info.id, trial.time[t], ToString(h));
        const auto row = scores[Index(h)].row(static_cast<Eigen::Index>(t));
        for (Eigen::Index c = 0; c < row.size(); ++c) {
          out += ',';
          out += Score(row[c]);
        }
        const intent::HandIntention& hi = intentions[Index(h)];
        out += fmt::format(",{},{},{}\n", hi.target, hi.has_prediction() ? study::ToString(hi.phase) : "", bimanual);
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
