// intentscope-cli evaluate STUDY --out DIR: the paper's section VII on a
// study — cross-validation across users and hands, ablation, window sweep,
// earliness, fixation baseline, hand-over detection — written as
// report.json, report.md and figures (SVG and PNG). docs/REPORT.md.

#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#ifdef INTENTSCOPE_CLI_PNG
#include "widgets/figures/report_files.h"
#endif
#include "engine/eval/dataset.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/folds.h"
#include "engine/eval/report.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

// The defaults are the engine's (one recipe, one place); --help shows them.
const eval::EvaluationOptions kEvaluationDefaults;

struct EvaluateArgs {
  std::string study;
  std::string out;
  std::uint64_t seed = kEvaluationDefaults.seed;
  unsigned threads = 0;
  std::string scoring{intent::ToString(kEvaluationDefaults.training.scoring)};
  gaze::AoiShapes aoi_shapes = features::StudyFeaturesOptions{}.features.aoi.shapes;
  bool png = true;
  bool cache = true;
};

// On a terminal one line, rewritten in place and only when it changes. Into
// a pipe or a log, where a line without its newline is never seen, one line
// per stage and per 5 % of the run — per-trial progress would otherwise put
// thousands of lines into the log.
void ProgressLine(double fraction, const std::string& stage) {
  static const bool terminal = ::isatty(STDERR_FILENO) != 0;
  static std::string last;
  static int last_step = -1;
  if (terminal) {
    std::string line = fmt::format("\r[{:3.0f}%] {:<60}", 100 * fraction, stage);
    if (line == last) return;
    std::cerr << line << std::flush;
    last = std::move(line);
    return;
  }
  const int step = static_cast<int>(fraction * 20);
  if (stage == last && step == last_step) return;
  std::cerr << fmt::format("[{:3.0f}%] {}\n", 100 * fraction, stage) << std::flush;
  last = stage;
  last_step = step;
}

void Evaluate(const EvaluateArgs& a) {
  const auto started = std::chrono::steady_clock::now();
  const auto dir = ResolveStudy(a.study);
  const study::LoadedStudy loaded = study::LoadStudy(dir, {a.threads});
  eval::EvaluationOptions options;
  // Fail before the minutes of feature computation, not after.
  std::vector<std::string> participants;
  for (const study::Participant& p : loaded.study.participants) participants.push_back(p.id);
  eval::UserFolds(participants, options.user_folds, a.seed);
  features::StudyFeaturesOptions fopts;
  fopts.threads = a.threads;
  fopts.features.aoi.shapes = a.aoi_shapes;
  options.seed = a.seed;
  options.threads = a.threads;
  options.training.fit.threads = a.threads;
  options.training.scoring = *intent::ParseScoring(a.scoring);
  options.progress = [](double f, const eval::EvaluationStage& stage) {
    // Not one line per trial in a log.
    ProgressLine(f, stage.kind == eval::EvaluationStage::Kind::kFeatures ? "features" : eval::Describe(stage));
  };
  const eval::Report report =
      eval::EvaluateStudy(loaded.study, loaded.labels, options, fopts,
                          a.cache ? features::DefaultFeatureCacheDir() : std::filesystem::path());
  if (::isatty(STDERR_FILENO)) std::cerr << "\n";
#ifdef INTENTSCOPE_CLI_PNG
  const std::vector<std::filesystem::path> written = figures::WriteReportFiles(report, a.out, a.png);
#else
  const std::vector<std::filesystem::path> written = eval::WriteReport(report, a.out);
#endif
  for (const eval::Finding& f : eval::CheckFindings(report))
    std::cout << fmt::format("{} [{}] {} ({})\n", f.holds ? "holds:" : "FAILS:", intent::ToString(f.rule), f.claim,
                             f.detail);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << fmt::format("wrote {} files to {} in {:.1f} s\n", written.size(), a.out, seconds);
}

}  // namespace

void AddEvaluateCommand(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Reproduce the paper's evaluation on a study (report + figures)");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("--out", args->out, "Report directory (created if needed)")->required();
  cmd->add_option("--seed", args->seed, "Seed of the user-fold assignment");
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)");
  cmd->add_option("--scoring", args->scoring,
                  "The rule the report leads with: likelihood-ratio (against the not-the-target models) or "
                  "likelihood (the paper's rule); both are computed and reported (docs/INTENT.md, docs/REPORT.md)")
      ->check(CLI::IsMember({"likelihood-ratio", "likelihood"}));
  AddAoiShapesOption(cmd, args->aoi_shapes);
  cmd->add_flag("!--no-png", args->png, "Write SVG figures only (no PNG at 300 dpi, no PDF)");
  cmd->add_flag("!--no-cache", args->cache,
                "Compute the features without the feature cache ($XDG_CACHE_HOME/intentscope/features)");
  cmd->callback([args] { Evaluate(*args); });
}

}  // namespace intentscope::cli
