// intentscope-cli import FORMAT SRC --out STUDY [options]: a recording made
// elsewhere as a study (docs/IMPORT.md), written atomically; prints one line
// per input stream (what was used, what dropped and why), per object, per
// derived grasp, and the import's notes.
//   import hot3d RECORDING --out STUDY   a HOT3D / Project Aria recording folder
//   import mapped MAPPING.json --out STUDY   CSV logs described by a mapping file
// Every option's default comes from the engine's options structs
// (engine/importers/hot3d.h, mapped_csv.h). Ctrl-C cancels cleanly: nothing
// is written.

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "engine/importers/hot3d.h"
#include "engine/importers/mapped_csv.h"
#include "engine/importers/option_text.h"

namespace intentscope::cli {
namespace {

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnInterrupt(int) { interrupted = true; }

void Print(const importers::ImportSummary& summary) {
  for (const std::string& line : importers::SummaryLines(summary)) std::cout << line << "\n";
  if (summary.cancelled) {
    std::cout << "cancelled: nothing was written\n";
  } else {
    std::cout << "wrote " << summary.study.string() << "\n";
  }
}

// Ctrl-C sets the engine's cancel flag while the import runs.
struct InterruptScope {
  using Handler = void (*)(int);
  Handler previous;
  InterruptScope() : previous(std::signal(SIGINT, OnInterrupt)) { interrupted = false; }
  ~InterruptScope() { std::signal(SIGINT, previous); }
};

void AddHot3d(CLI::App* import) {
  struct Args {
    std::string source, out, library, device = "dvt-s", gaze = "auto", clock = "derived", world = "aligned";
    std::vector<std::string> boxes, regions, pickable;
    std::string default_box, hand_box;
    bool overwrite = false;
    importers::Hot3dOptions options;
  };
  auto a = std::make_shared<Args>();
  importers::Hot3dOptions& o = a->options;
  importers::GraspRule& g = o.grasp;
  a->hand_box = fmt::format("{},{},{}", o.hand_box.x(), o.hand_box.y(), o.hand_box.z());
  CLI::App* cmd = import->add_subcommand(
      "hot3d",
      "A HOT3D / Project Aria recording folder (metadata.json, headset_trajectory.csv, dynamic_objects.csv, "
      "umetrack_hand_pose_trajectory.jsonl, mps/): one participant, one trial; grasps and labels derived");
  cmd->add_option("SRC", a->source, "The recording folder (e.g. …/Aria/P0003_c701bd11)")->required();
  cmd->add_option("--out", a->out, "The study folder to write (must not exist, unless --overwrite)")->required();
  cmd->add_flag("--overwrite", a->overwrite, "Replace an existing study at --out (atomically)");
  cmd->add_option(
      "--object-library", a->library,
      "Folder of <uid>.glb meshes and instance.json (default: SRC/../../object_library, then SRC/../object_library)");
  cmd->add_option("--device", a->device, "Aria subtype, for the CAD CPF-to-device translation")
      ->check(CLI::IsMember({"dvt-s", "dvt-l"}));
  cmd->add_option("--gaze", a->gaze,
                  "MPS eye gaze: auto (personalized when present, else general), personalized, general")
      ->check(CLI::IsMember({"auto", "personalized", "general"}));
  cmd->add_option("--clock-offset-ns", a->clock,
                  "device_time_ns - timecode_ns, or 'derived' (from mps/slam/closed_loop_trajectory.csv: the median "
                  "offset of the headset poses found there)");
  cmd->add_option("--clock-match-tolerance", o.clock_match_tolerance,
                  "m: a headset pose matches a closed-loop pose within this");
  cmd->add_option("--gaze-time-tolerance", o.gaze_time_tolerance,
                  "s: a gaze sample further outside the headset trajectory is an error");
  cmd->add_option("--frame-rate", o.frame_rate, "Hz of the study's frame timeline")->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--world", a->world,
                  "aligned (z up, the wearer facing +y, origin below the mean eye position at the lowest object "
                  "bottom) or hot3d (HOT3D's world unchanged)")
      ->check(CLI::IsMember({"aligned", "hot3d"}));
  cmd->add_option(
      "--object-box", a->boxes,
      "NAME=SX,SY,SZ: the box (m, object frame, centred at its origin) of an object without a mesh; repeatable");
  cmd->add_option("--default-object-box", a->default_box,
                  "SX,SY,SZ: the box of every other object without a mesh (default: none, such objects are skipped)");
  cmd->add_option("--pickable", a->pickable,
                  "Instance name of a pickable object; repeatable (default: every object that moved)");
  cmd->add_option("--moved-distance", o.moved_distance,
                  "m: an object whose centre leaves its first position by more moved");
  cmd->add_option("--place-region", a->regions,
                  "NAME=CX,CY,CZ,SX,SY,SZ: a placeable region, an axis-aligned box in HOT3D world coordinates (m); "
                  "repeatable (default: none, place intentions are not estimated)");
  cmd->add_option("--hand-box", a->hand_box, "SX,SY,SZ: the grippers' AOI box (m), centred at the wrist");
  cmd->add_option("--quaternion-tolerance", o.quaternion_tolerance,
                  "A pose quaternion whose norm is off 1 by more is an error");
  cmd->add_option("--speed-window", g.speed_window, "s: centred window of the objects' speed estimate");
  cmd->add_option("--moving-speed", g.moving_speed, "m/s: an object faster than this moves");
  cmd->add_option("--rest-duration", g.rest_duration, "s: a pause at least this long ends a motion");
  cmd->add_option("--min-motion-duration", g.min_motion_duration, "s: shorter motions are ignored");
  cmd->add_option("--grasp-distance", g.grasp_distance,
                  "m: a moving object with a wrist this close (to its box, or centre) is held by that hand");
  cmd->add_option("--release-distance", g.release_distance, "m: after the release the hand has left beyond this");
  cmd->add_option("--max-pick-duration", g.max_pick_duration, "s: the longest pick segment before a grasp");
  cmd->callback([a] {
    importers::Hot3dOptions options = a->options;
    options.object_library = a->library;
    options.device = a->device == "dvt-l" ? importers::AriaSubtype::kDvtL : importers::AriaSubtype::kDvtS;
    options.gaze = a->gaze == "personalized" ? importers::GazeModel::kPersonalized
                   : a->gaze == "general"    ? importers::GazeModel::kGeneral
                                             : importers::GazeModel::kAuto;
    options.clock_offset_ns = importers::ParseClockOffset(a->clock, "--clock-offset-ns");
    options.world = a->world == "hot3d" ? importers::WorldFrame::kHot3d : importers::WorldFrame::kAligned;
    for (const std::string& b : a->boxes) {
      auto [name, size] = importers::ParseObjectBox(b, "--object-box");
      options.object_boxes[name] = size;
    }
    if (!a->default_box.empty())
      options.default_object_box = importers::ParseBoxSize(a->default_box, "--default-object-box");
    options.pickable = a->pickable;
    for (const std::string& r : a->regions)
      options.place_regions.push_back(importers::ParsePlaceRegion(r, "--place-region"));
    options.hand_box = importers::ParseBoxSize(a->hand_box, "--hand-box");
    importers::WriteOptions write;
    write.overwrite = a->overwrite;
    const InterruptScope scope;
    Print(importers::ImportHot3d(a->source, a->out, options, write, {}, &interrupted));
  });
}

void AddMapped(CLI::App* import) {
  struct Args {
    std::string mapping, out;
    bool overwrite = false;
    importers::MappedCsvOptions options;
  };
  auto a = std::make_shared<Args>();
  importers::MappedCsvOptions& o = a->options;
  CLI::App* cmd = import->add_subcommand(
      "mapped",
      "CSV logs described by a JSON mapping file (streams, columns, units, axes, trials, scene; docs/IMPORT.md)");
  cmd->add_option("SRC", a->mapping, "The mapping file (JSON)")->required();
  cmd->add_option("--out", a->out, "The study folder to write (must not exist, unless --overwrite)")->required();
  cmd->add_flag("--overwrite", a->overwrite, "Replace an existing study at --out (atomically)");
  cmd->add_option("--frame-rate", o.frame_rate, "Hz of the study's frame timeline")->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--quaternion-tolerance", o.quaternion_tolerance,
                  "A quaternion whose norm is off 1 by more is an error (within it, it is normalized)");
  cmd->add_option("--gaze-time-tolerance", o.gaze_time_tolerance,
                  "s: a gaze sample further outside every pose stream's time range is an error");
  cmd->add_option("--threads", o.threads, "Trials read in parallel (0 = all cores)");
  cmd->callback([a] {
    importers::WriteOptions write;
    write.overwrite = a->overwrite;
    const InterruptScope scope;
    Print(importers::ImportMappedCsv(a->mapping, a->out, a->options, write, {}, &interrupted));
  });
}

}  // namespace

void AddImportCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "import",
      "Import a recording made elsewhere as a study (docs/IMPORT.md): import hot3d|mapped SRC --out STUDY "
      "(each format's --help lists its options and defaults)");
  cmd->require_subcommand(1);
  AddHot3d(cmd);
  AddMapped(cmd);
}

}  // namespace intentscope::cli
