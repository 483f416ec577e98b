#include "engine/study/study_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/parallel_for.h"
#include "engine/common/xxhash64.h"
#include "engine/scene/scene_json.h"
#include "engine/study/csv_cells.h"
#include "engine/study/study_files.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace detail;

// The size and XXH64 of a stream file, recorded in the manifest.
struct StreamCheck {
  std::size_t bytes = 0;
  std::string xxh64;
};
using StreamChecks = std::array<StreamCheck, kStreamCount>;

// Formats the rows of one stream file; remembers whether any value was not
// finite (a study holding one would not load back, so SaveStudy refuses it).
class RowWriter {
 public:
  explicit RowWriter(std::string& out) : out_(out) { out_.clear(); }
  std::string& out() { return out_; }
  void Number(double v) {
    out_.push_back(',');
    if (!std::isfinite(v)) {
      finite_ = false;
      v = 0.0;
    }
    AppendDecimal(out_, v);
  }
  void Time(double t) {
    if (!std::isfinite(t)) finite_ = false;
    AppendDecimal(out_, std::isfinite(t) ? t : 0.0);
  }
  void Flag(bool b) { out_ += b ? ",1" : ",0"; }
  void Empty() { out_.push_back(','); }
  void Pose(const scene::Pose& p) {
    for (int k = 0; k < 3; ++k) Number(p.position[k]);
    const auto& q = p.orientation;
    Number(q.w());
    Number(q.x());
    Number(q.y());
    Number(q.z());
  }
  void EndRow() { out_.push_back('\n'); }
  // Writes the file (into the staging folder) and returns what the manifest records of it.
  StreamCheck Write(const Trial& trial, const fs::path& path) const {
    if (!finite_) {
      throw std::invalid_argument(
          fmt::format("SaveStudy: trial '{}' has a non-finite value for {}", trial.info.id, path.string()));
    }
    WriteNewFile(path, out_);
    return {out_.size(), XxHash64Hex(out_)};
  }

 private:
  std::string& out_;
  bool finite_ = true;
};

StreamChecks WriteTrial(const Trial& trial, const fs::path& trial_dir, std::string& buffer) {
  const std::size_t n = trial.FrameCount();
  const std::size_t objects = trial.object_ids.size();
  if (n == 0) throw std::invalid_argument(fmt::format("SaveStudy: trial '{}' has no frames", trial.info.id));
  if (trial.gaze.size() != n || trial.head.size() != n || trial.hands[0].size() != n || trial.hands[1].size() != n ||
      trial.object_poses.size() != n * objects) {
    throw std::invalid_argument(fmt::format("SaveStudy: trial '{}' has streams of different lengths", trial.info.id));
  }
  fs::create_directories(trial_dir);
  StreamChecks checks;
  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const char* c : kGazeColumns)
      if (std::string_view(c) != "t") (w.out() += ',') += c;
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      const GazeSample& g = trial.gaze[i];
      w.Time(trial.time[i]);
      w.Flag(g.valid);
      for (int k = 0; k < 3; ++k) w.Number(g.origin[k]);
      for (int k = 0; k < 3; ++k) {
        if (g.valid)
          w.Number(g.direction[k]);
        else
          w.Empty();  // no information: empty cells
      }
      w.EndRow();
    }
    checks[kGaze] = w.Write(trial, trial_dir / "gaze.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t,x,y,z,qw,qx,qy,qz\n";
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      w.Pose(trial.head[i]);
      w.EndRow();
    }
    checks[kHead] = w.Write(trial, trial_dir / "head.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const ColumnSpec& c : HandsLayout())
      if (c.name != "t") (w.out() += ',') += c.name;
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      for (Hand h : kBothHands) {
        const HandSample& s = trial.hand(h, i);
        w.Flag(s.valid);
        w.Flag(s.trigger);
        w.Pose(s.pose);
      }
      w.EndRow();
    }
    checks[kHands] = w.Write(trial, trial_dir / "hands.csv");
  }
  {
    RowWriter w(buffer);
    w.out() += "t";
    for (const std::string& id : trial.object_ids)
      for (const char* s : kPoseSuffixes) fmt::format_to(std::back_inserter(w.out()), ",{}_{}", id, s);
    w.EndRow();
    for (std::size_t i = 0; i < n; ++i) {
      w.Time(trial.time[i]);
      for (std::size_t k = 0; k < objects; ++k) w.Pose(trial.ObjectPose(i, k));
      w.EndRow();
    }
    checks[kObjects] = w.Write(trial, trial_dir / "objects.csv");
  }
  return checks;
}

// The entries of a study folder that SaveStudy writes; anything else in a
// folder it replaces is carried over.
bool WrittenBySaveStudy(const fs::path& name) {
  return name == kManifestFileName || name == kLabelsFileName || name == "trials";
}

}  // namespace

void SaveStudy(const Study& study, const Labels& labels, const fs::path& dir) {
  SaveStudy(study, labels, dir, SaveOptions{});
}

bool SaveStudy(const Study& study, const Labels& labels, const fs::path& dir, const SaveOptions& options) {
  if (!(study.frame_rate > 0.0) || !std::isfinite(study.frame_rate))
    throw std::invalid_argument("SaveStudy: frame_rate must be positive");
  std::vector<const Trial*> trials;
  for (const Participant& part : study.participants)
    for (const Block& block : part.blocks)
      for (const Trial& t : block.trials) {
        if (!UsableAsFileName(t.info.id))
          throw std::invalid_argument(fmt::format("SaveStudy: trial id '{}' cannot be used as a file name", t.info.id));
        trials.push_back(&t);
      }
  if (fs::is_directory(dir) && !fs::is_empty(dir) && !fs::exists(dir / kManifestFileName))
    throw std::runtime_error(fmt::format("SaveStudy: refusing to replace '{}': the folder is not empty and holds no {}",
                                         dir.string(), kManifestFileName));

  DirectoryReplacement replacement(dir);
  const fs::path& out = replacement.staging();
  fs::create_directories(out / "trials");
  std::vector<std::string> buffers(DefaultThreadCount());
  std::vector<StreamChecks> checks(trials.size());
  ParallelFor(trials.size(), static_cast<unsigned>(buffers.size()), [&](std::size_t i, unsigned worker) {
    checks[i] = WriteTrial(*trials[i], out / "trials" / trials[i]->info.id, buffers[worker]);
  });
  WriteNewFile(out / kLabelsFileName, LabelsToCsv(labels));

  // The manifest, laid out for reading and diffing: one line per scene
  // object and per trial.
  auto str = [](const std::string& v) { return ordered_json(v).dump(); };
  std::string m = "{\n";
  m += fmt::format("  \"format\": \"{}\",\n", kFormatName);
  m += fmt::format("  \"schema_version\": {},\n", kStudySchemaVersion);
  m += fmt::format("  \"name\": {},\n", str(study.name));
  m += fmt::format("  \"frame_rate\": {},\n", ordered_json(study.frame_rate).dump());
  const ordered_json scene_json = ordered_json::parse(scene::SceneToJson(study.scene).dump());
  m += "  \"scene\": {";
  for (const auto& [key, value] : scene_json.items())
    if (key != "objects") m += fmt::format("\"{}\": {}, ", key, value.dump());
  m += "\"objects\": [";
  const ordered_json& scene_objects = scene_json.at("objects");
  for (std::size_t i = 0; i < scene_objects.size(); ++i) m += (i ? ",\n    " : "\n    ") + scene_objects[i].dump();
  m += "\n  ]},\n  \"participants\": [";
  std::size_t next = 0;  // into trials and checks, in the same order
  for (std::size_t p = 0; p < study.participants.size(); ++p) {
    const Participant& part = study.participants[p];
    m += fmt::format("{}\n    {{\"id\": {}, \"blocks\": [", p ? "," : "", str(part.id));
    for (std::size_t bi = 0; bi < part.blocks.size(); ++bi) {
      const Block& block = part.blocks[bi];
      m += fmt::format("{}\n      {{\"type\": \"{}\", \"trials\": [", bi ? "," : "", ToString(block.type));
      for (std::size_t ti = 0; ti < block.trials.size(); ++ti, ++next) {
        const Trial& t = block.trials[ti];
        const std::string base = "trials/" + t.info.id + "/";
        ordered_json streams, stream_checks;
        for (int s = 0; s < kStreamCount; ++s) {
          streams[kStreamNames[s]] = base + kStreamNames[s] + ".csv";
          stream_checks[kStreamNames[s]] = {{"bytes", checks[next][s].bytes}, {"xxh64", checks[next][s].xxh64}};
        }
        const ordered_json tj{{"id", t.info.id},
                              {"index", t.info.index},
                              {"pick_target", t.info.pick_target},
                              {"place_target", t.info.place_target},
                              {"cue_color", t.info.cue_color},
                              {"start_time", t.time.empty() ? 0.0 : t.time.front()},
                              {"frames", t.FrameCount()},
                              {"streams", streams},
                              {"stream_checks", stream_checks}};
        m += (ti ? ",\n        " : "\n        ") + tj.dump();
      }
      m += "\n      ]}";
    }
    m += "\n    ]}";
  }
  m += "\n  ]\n}\n";
  WriteNewFile(out / kManifestFileName, m);

  if (options.extra && !options.extra(out)) return false;
  // What else the old folder holds stays (hard links: no copy of the data).
  if (options.carry_over && fs::is_directory(replacement.target())) {
    for (const fs::directory_entry& e : fs::directory_iterator(replacement.target())) {
      if (WrittenBySaveStudy(e.path().filename())) continue;
      std::error_code ec;
      fs::copy(e.path(), out / e.path().filename(),
               fs::copy_options::recursive | fs::copy_options::create_hard_links | fs::copy_options::copy_symlinks, ec);
      if (ec)
        throw std::runtime_error(
            fmt::format("SaveStudy: cannot carry '{}' over into the new study: {}", e.path().string(), ec.message()));
    }
  }
  replacement.Commit();
  return true;
}

}  // namespace intentscope::study
