// intentscope-cli labels …: work on a study's labels (docs/FORMAT.md,
// "Labels" and "Checking and comparing labels").
//   labels check STUDY [--labels FILE | --version V]   the rules of engine/study/label_rules.h;
//                                                       exit 1 if any is broken
//   labels diff STUDY A B                              segments added, removed, retargeted, moved
//   labels versions STUDY                              the label versions in STUDY/labels (label_versions.h)
// Each sub-subcommand is added by its own Add…(CLI::App* labels) below.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/study_argument.h"
#include "engine/common/input_error.h"
#include "engine/common/atomic_file.h"
#include "engine/study/eaf_io.h"
#include "engine/study/label_rules.h"
#include "engine/study/label_versions.h"
#include "engine/study/study_io.h"

namespace intentscope::cli {
namespace {

namespace fs = std::filesystem;

// The study's recordings, whatever its labels.csv holds: checking that file
// is this command's job, so LoadStudy must not refuse the study over it.
study::Study LoadRecordings(const fs::path& dir) {
  study::LoadOptions options;
  options.read_labels = false;
  return study::LoadStudy(dir, options).study;
}

// A labels argument of `diff`: an existing file, else the version
// STUDY/labels/<name>.csv.
fs::path ResolveLabelsArgument(const fs::path& dir, const std::string& argument) {
  if (fs::is_regular_file(argument)) return argument;
  // The study's own labels by name, as `labels versions` and the study dock call them.
  if (argument == study::kLabelsFileName) return study::FileInsideStudy(dir, study::kLabelsFileName);
  if (const auto problem = study::LabelVersionNameProblem(argument))
    throw std::runtime_error(fmt::format("no labels file '{}' (and no version: {})", argument, *problem));
  const fs::path version = study::LabelVersionPath(dir, argument);
  if (fs::is_regular_file(version)) return version;
  throw std::runtime_error(fmt::format("no labels file '{}' (and no version {})", argument, version.string()));
}

// "+3", "-2", "0", "+1.5": a shift in frames, rounded to 0.01 frame.
std::string Frames(double frames) {
  const double rounded = std::round(frames * 100.0) / 100.0;
  if (rounded == 0.0) return "0";
  return fmt::format("{:+g}", rounded);
}

std::string Describe(const study::Segment& s) {
  return fmt::format("{} {} {} {} [{}, {}]", s.trial, ToString(s.hand), ToString(s.phase), s.target, s.start, s.end);
}

struct CheckArgs {
  std::string study;
  std::string labels;
  std::string version;
};

void RunCheck(const CheckArgs& args) {
  const fs::path dir = ResolveStudy(args.study);
  const study::Study s = LoadRecordings(dir);

  study::LabelsFile file;
  if (!args.labels.empty()) {
    file = study::ReadLabelsUnchecked(args.labels);
  } else if (!args.version.empty()) {
    const fs::path path = study::LabelVersionPath(dir, args.version);
    if (!fs::is_regular_file(path))
      throw std::runtime_error(fmt::format("no label version '{}' ({} does not exist)", args.version, path.string()));
    file = study::ReadLabelsUnchecked(path);
  } else if (const fs::path labels = study::FileInsideStudy(dir, study::kLabelsFileName); fs::is_regular_file(labels)) {
    file = study::ReadLabelsUnchecked(labels);
  } else {
    // No labels file: the default labels; LINE is then the segment's number.
    file.file = "(default labels)";
    file.labels = study::DefaultLabels(s);
    for (std::size_t i = 0; i < file.labels.size(); ++i) file.lines.push_back(i + 1);
  }

  const auto violations = study::CheckLabels(s, file.labels);
  std::set<std::size_t> bad_segments;
  for (const study::LabelViolation& v : violations) {
    std::string line = fmt::format("{}:{}: {} {}: {}: {}", file.file, file.lines[v.index], v.trial, ToString(v.hand),
                                   ToString(v.rule), v.detail);
    if (v.other != study::LabelViolation::kNoOther) line += fmt::format(" (line {})", file.lines[v.other]);
    std::cout << line << "\n";
    bad_segments.insert(v.index);
  }
  std::set<std::string> trials;
  for (const study::Segment& seg : file.labels) trials.insert(seg.trial);
  if (!violations.empty()) {
    std::cout << fmt::format("{}: {} violation{} in {} of {} segments\n", file.file, violations.size(),
                             violations.size() == 1 ? "" : "s", bad_segments.size(), file.labels.size());
    std::cout.flush();
    throw CLI::RuntimeError(1);
  }
  std::cout << fmt::format("{}: {} segments in {} trials, every rule kept\n", file.file, file.labels.size(),
                           trials.size());
}

void AddCheck(CLI::App* labels) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = labels->add_subcommand(
      "check",
      "Check the labels against the rules (start < end inside the trial, a target of the scene that "
      "fits the phase, no overlap per hand); prints FILE:LINE: TRIAL HAND: RULE: detail for every "
      "broken rule and exits 1 if any");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  auto* file = cmd->add_option("--labels", args->labels,
                               "Labels CSV to check (default: the study's labels.csv, or its default labels "
                               "if it has none)");
  cmd->add_option("--version", args->version, "Check the label version STUDY/labels/V.csv")->excludes(file);
  cmd->callback([args] { RunCheck(*args); });
}

struct DiffArgs {
  std::string study, a, b;
};

void RunDiff(const DiffArgs& args) {
  const fs::path dir = ResolveStudy(args.study);
  const study::Study s = LoadRecordings(dir);
  const study::LabelsFile a = study::ReadLabelsUnchecked(ResolveLabelsArgument(dir, args.a));
  const study::LabelsFile b = study::ReadLabelsUnchecked(ResolveLabelsArgument(dir, args.b));
  const study::LabelsDiff diff = study::DiffLabels(a.labels, b.labels, s.frame_rate);

  std::size_t count[4] = {0, 0, 0, 0};
  for (const study::LabelDifference& d : diff.differences) {
    ++count[static_cast<int>(d.change)];
    const study::Segment* sa = d.change == study::LabelChange::kAdded ? nullptr : &a.labels[d.a_index];
    const study::Segment* sb = d.change == study::LabelChange::kRemoved ? nullptr : &b.labels[d.b_index];
    switch (d.change) {
      case study::LabelChange::kAdded:
        std::cout << fmt::format("added {} (B line {})\n", Describe(*sb), b.lines[d.b_index]);
        break;
      case study::LabelChange::kRemoved:
        std::cout << fmt::format("removed {} (A line {})\n", Describe(*sa), a.lines[d.a_index]);
        break;
      case study::LabelChange::kRetargeted:
        std::cout << fmt::format(
            "retargeted {} {} {} {} -> {}: start {} frames, end {} frames (A line {}, B line {})\n", sa->trial,
            ToString(sa->hand), ToString(sa->phase), sa->target, sb->target, Frames(d.start_shift_frames),
            Frames(d.end_shift_frames), a.lines[d.a_index], b.lines[d.b_index]);
        break;
      case study::LabelChange::kMoved:
        std::cout << fmt::format("moved {} {} {} {}: start {} frames, end {} frames (A line {}, B line {})\n",
                                 sa->trial, ToString(sa->hand), ToString(sa->phase), sa->target,
                                 Frames(d.start_shift_frames), Frames(d.end_shift_frames), a.lines[d.a_index],
                                 b.lines[d.b_index]);
        break;
    }
  }
  std::cout << fmt::format("{} added, {} removed, {} retargeted, {} moved, {} unchanged\n",
                           count[static_cast<int>(study::LabelChange::kAdded)],
                           count[static_cast<int>(study::LabelChange::kRemoved)],
                           count[static_cast<int>(study::LabelChange::kRetargeted)],
                           count[static_cast<int>(study::LabelChange::kMoved)], diff.unchanged);
}

void AddDiff(CLI::App* labels) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* cmd = labels->add_subcommand(
      "diff",
      "Compare two label sets of a study: segments added, removed, retargeted and moved (boundary "
      "shifts in frames); one line each, then a summary");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option(
         "a", args->a,
         "The labels before: a CSV file, labels.csv (the study's own), or a version name (STUDY/labels/NAME.csv)")
      ->required();
  cmd->add_option("b", args->b, "The labels after: a CSV file, labels.csv or a version name")->required();
  cmd->callback([args] { RunDiff(*args); });
}

void RunVersions(const std::string& argument) {
  const fs::path dir = ResolveStudy(argument);
  const std::vector<study::LabelVersion> versions = study::ListLabelVersions(dir);
  if (versions.empty()) {
    std::cout << fmt::format("no label versions in {}\n", (dir / study::kLabelVersionsDir).string());
    return;
  }
  std::size_t name_width = 4, based_width = 8;
  for (const study::LabelVersion& v : versions) {
    name_width = std::max(name_width, v.name.size());
    based_width = std::max(based_width, v.based_on.size());
  }
  const auto or_dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  std::cout << fmt::format("{:<{}}  {:<20}  {:<{}}  {:>8}  {}\n", "name", name_width, "created", "based on",
                           based_width, "segments", "sha256");
  for (const study::LabelVersion& v : versions) {
    std::cout << fmt::format("{:<{}}  {:<20}  {:<{}}  {:>8}  {}{}\n", v.name, name_width, or_dash(v.created),
                             or_dash(v.based_on), based_width, v.segments ? std::to_string(*v.segments) : "?",
                             v.sha256.substr(0, 12), v.listed ? "" : "  (not in the manifest)");
  }
}

void AddVersions(CLI::App* labels) {
  auto study = std::make_shared<std::string>();
  CLI::App* cmd = labels->add_subcommand(
      "versions",
      "List the label versions of a study (STUDY/labels/NAME.csv and labels/manifest.json): name, "
      "created, based on, segments, the first 12 hex digits of the file's SHA-256");
  cmd->add_option("study", *study, kStudyHelp)->required();
  cmd->callback([study] { RunVersions(*study); });
}

// The study and the labels a command starts from: --labels FILE, else the
// study's own, as LoadStudy reads them (labels.csv, or the default labels).
study::LoadedStudy LoadWithLabels(const fs::path& dir, const std::string& file) {
  study::LoadOptions options;
  options.read_labels = file.empty();
  study::LoadedStudy loaded = study::LoadStudy(dir, options);
  if (!file.empty()) loaded.labels = study::LoadLabels(file, loaded.study);
  return loaded;
}

struct ExportArgs {
  std::string study, labels, format = "eaf", out, trial, author;
};

void RunExport(const ExportArgs& args) {
  const fs::path dir = ResolveStudy(args.study);
  const study::LoadedStudy loaded = LoadWithLabels(dir, args.labels);
  const study::Study& s = loaded.study;
  const study::Labels& labels = loaded.labels;
  study::EafExportOptions options;
  options.author = args.author;
  if (!args.trial.empty()) {
    WriteFileAtomically(args.out, study::LabelsToEaf(labels, s, args.trial, options));
    std::cout << fmt::format("wrote {} (trial {})\n", args.out, args.trial);
    return;
  }
  // A whole study: one file per trial (an EAF describes one recording).
  fs::create_directories(args.out);
  std::size_t files = 0;
  for (const study::Participant& p : s.participants)
    for (const study::Block& b : p.blocks)
      for (const study::Trial& t : b.trials) {
        WriteFileAtomically(fs::path(args.out) / (t.info.id + ".eaf"),
                            study::LabelsToEaf(labels, s, t.info.id, options));
        ++files;
      }
  std::cout << fmt::format("wrote {} ELAN files (one per trial) to {}\n", files, args.out);
}

void AddExport(CLI::App* labels) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd =
      labels->add_subcommand("export",
                             "Write the labels as ELAN 3.0 files (.eaf): one tier per hand, annotations \"pick a3\" / "
                             "\"place b5\" in ms (docs/FORMAT.md, \"ELAN\")");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("--format", args->format, "Output format")->check(CLI::IsMember({"eaf"}));
  cmd->add_option("--out", args->out, "The .eaf file with --trial; else a folder that gets one <trial>.eaf per trial")
      ->required();
  cmd->add_option("--trial", args->trial, "Export only this trial, into the file --out");
  cmd->add_option("--labels", args->labels, "Labels CSV to export (default: the study's)");
  cmd->add_option("--author", args->author, "AUTHOR of the ELAN documents");
  cmd->callback([args] { RunExport(*args); });
}

struct ImportArgs {
  std::string study, labels, format = "eaf", out, trial;
  std::vector<std::string> files;
};

void RunImport(const ImportArgs& args) {
  const fs::path dir = ResolveStudy(args.study);
  const study::LoadedStudy loaded = LoadWithLabels(dir, args.labels);
  const study::Study& s = loaded.study;
  if (!args.trial.empty() && args.files.size() != 1)
    throw std::invalid_argument("--trial names the trial of one file; give exactly one .eaf with it");
  // The imported trials replace their segments; every other trial keeps its own.
  std::map<std::string, study::Labels> imported;
  for (const std::string& file : args.files) {
    study::Labels segments = study::LabelsFromEafFile(file, s, args.trial);
    // The trial: --trial, else the segments' (LabelsFromEaf took it from the
    // header); a file without annotations clears the trial its name names.
    std::string key = !args.trial.empty() ? args.trial
                      : !segments.empty() ? segments.front().trial
                                          : fs::path(file).stem().string();
    if (!s.FindTrial(key))
      throw InputError(file, 0, 0, "trial", fmt::format("no annotations, and no trial '{}' in the study", key));
    if (!imported.emplace(key, std::move(segments)).second)
      throw std::invalid_argument(fmt::format("{}: trial {} is given twice", file, key));
  }
  study::Labels out;
  for (const study::Segment& seg : loaded.labels)
    if (!imported.count(seg.trial)) out.push_back(seg);
  std::size_t added = 0;
  for (auto& [trial, segments] : imported) {
    added += segments.size();
    out.insert(out.end(), segments.begin(), segments.end());
  }
  study::SaveLabels(out, args.out);
  std::cout << fmt::format("wrote {}: {} segments, {} of them from {} ELAN file{}\n", args.out, out.size(), added,
                           args.files.size(), args.files.size() == 1 ? "" : "s");
}

void AddImport(CLI::App* labels) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = labels->add_subcommand(
      "import",
      "Read ELAN 3.0 files back: each file's trial gets its segments, every other trial keeps the "
      "study's; the result is written as a labels CSV (never over a recording)");
  cmd->add_option("study", args->study, kStudyHelp)->required();
  cmd->add_option("files", args->files, ".eaf files, one per trial")->required();
  cmd->add_option("--format", args->format, "Input format")->check(CLI::IsMember({"eaf"}));
  cmd->add_option("--out", args->out, "Labels CSV to write (atomically)")->required();
  cmd->add_option("--trial", args->trial,
                  "The trial of the one file given, if its header does not name it (ELAN may drop the "
                  "header property on saving)");
  cmd->add_option("--labels", args->labels, "The labels the other trials keep (default: the study's)");
  cmd->callback([args] { RunImport(*args); });
}

}  // namespace

void AddLabelsCommand(CLI::App& app) {
  CLI::App* labels =
      app.add_subcommand("labels", "Check, compare, list, export and import a study's pick/place labels");
  labels->require_subcommand(1);
  AddCheck(labels);
  AddDiff(labels);
  AddVersions(labels);
  AddExport(labels);
  AddImport(labels);
}

}  // namespace intentscope::cli
