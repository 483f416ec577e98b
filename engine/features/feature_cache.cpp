#include "engine/features/feature_cache.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <utility>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/common/atomic_file.h"
#include "engine/common/parallel_for.h"
#include "engine/common/xxhash64.h"
#include "engine/common/version.h"
#include "engine/scene/scene_json.h"

namespace intentscope::features {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kMagic = "INTENTSCOPE-FEATURE-CACHE\n";
constexpr std::uint32_t kFormatVersion = 1;
// Part of the key: raised whenever the same inputs give other features, so a
// table computed by the old rule is not read (the engine version need not
// change between such commits). 2: the invalid-gaze hold counts frames.
constexpr int kRulesRevision = 2;

// Every field the features depend on; a new option must be added here (the
// size checks fail to remind whoever adds one).
static_assert(sizeof(motion::TpaParams) == sizeof(motion::KalmanNoise) + 10 * sizeof(double));
static_assert(sizeof(motion::KalmanNoise) == 3 * sizeof(double));
/// Appends values' bytes; a fingerprint's input (never read back).
class Bytes {
 public:
  void Add(double v) { Raw(&v, sizeof v); }
  void Add(int v) { Raw(&v, sizeof v); }
  void Add(bool v) { out_.push_back(v ? '\1' : '\0'); }
  void Add(std::string_view s) {
    Add(static_cast<int>(s.size()));
    out_.append(s);
  }
  void Add(const scene::Pose& p) {
    for (int i = 0; i < 3; ++i) Add(p.position[i]);
    for (double q : {p.orientation.w(), p.orientation.x(), p.orientation.y(), p.orientation.z()}) Add(q);
  }
  std::string& str() { return out_; }

 private:
  void Raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

void AddOptions(Bytes& b, const FeatureOptions& o) {
  b.Add(o.aoi.sigma);
  b.Add(o.aoi.quadrature_steps);
  b.Add(static_cast<int>(o.aoi.shapes));
  b.Add(o.invalid_gaze_hold);
  b.Add(o.with_tpa);
  const motion::TpaParams& t = o.tpa;
  for (double v : {t.kalman.acceleration_psd, t.kalman.measurement_std, t.kalman.initial_velocity_std, t.temperature,
                   t.tension, t.still_speed, t.horizon_min_speed, t.horizon_min, t.horizon_max, t.sigma_target,
                   t.sigma_hand, t.held_object_margin, t.max_coast})
    b.Add(v);
}

/// XXH64 of every stream sample of `t` (field by field: no padding bytes).
std::uint64_t TrialDigest(const study::Trial& t) {
  Bytes b;
  b.str().reserve(t.FrameCount() * (8 * (7 + 7 + 2 * 7) + 4) + t.object_poses.size() * 56 + 256);
  b.Add(std::string_view(t.info.id));
  b.Add(static_cast<int>(t.info.block));
  for (double v : t.time) b.Add(v);
  for (const study::GazeSample& g : t.gaze) {
    for (int i = 0; i < 3; ++i) b.Add(g.origin[i]);
    for (int i = 0; i < 3; ++i) b.Add(g.direction[i]);
    b.Add(g.valid);
  }
  for (const scene::Pose& p : t.head) b.Add(p);
  for (const auto& hand : t.hands)
    for (const study::HandSample& s : hand) {
      b.Add(s.pose);
      b.Add(s.trigger);
      b.Add(s.valid);
    }
  for (const std::string& id : t.object_ids) b.Add(std::string_view(id));
  for (const scene::Pose& p : t.object_poses) b.Add(p);
  return XxHash64(b.str());
}

// ---- the file: magic, version, key, columns, trials (id, rows, both hands' values), checksum

void PutU64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }
void PutString(std::string& out, std::string_view s) {
  PutU64(out, s.size());
  out.append(s);
}

std::string Serialize(const StudyFeatureTables& t) {
  std::size_t bytes = 1024;
  for (const auto& v : t.values) bytes += 2 * static_cast<std::size_t>(v[0].size()) * sizeof(double) + 64;
  std::string out;
  out.reserve(bytes);
  out.append(kMagic);
  PutU64(out, kFormatVersion);
  PutString(out, t.key);
  PutU64(out, t.columns.size());
  for (const std::string& c : t.columns) PutString(out, c);
  PutU64(out, t.trial_ids.size());
  for (std::size_t i = 0; i < t.trial_ids.size(); ++i) {
    PutString(out, t.trial_ids[i]);
    PutU64(out, static_cast<std::uint64_t>(t.values[i][0].rows()));
    for (const Eigen::MatrixXd& m : t.values[i])
      out.append(reinterpret_cast<const char*>(m.data()), static_cast<std::size_t>(m.size()) * sizeof(double));
  }
  PutU64(out, XxHash64(out));
  return out;
}

/// Reads what Serialize wrote, checking every size against the bytes there are.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool U64(std::uint64_t& v) { return Raw(&v, sizeof v); }
  bool String(std::string& s) {
    std::uint64_t n = 0;
    if (!U64(n) || n > Left()) return false;
    s.assign(bytes_.substr(at_, n));
    at_ += n;
    return true;
  }
  bool Raw(void* to, std::size_t n) {
    if (n > Left()) return false;
    std::memcpy(to, bytes_.data() + at_, n);
    at_ += n;
    return true;
  }
  std::size_t Left() const { return bytes_.size() - at_; }

 private:
  std::string_view bytes_;
  std::size_t at_ = 0;
};

std::shared_ptr<StudyFeatureTables> Deserialize(std::string_view bytes, const std::string& key,
                                                const std::vector<const study::Trial*>& trials) {
  if (bytes.size() < kMagic.size() + 8 || bytes.substr(0, kMagic.size()) != kMagic) return nullptr;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (XxHash64(bytes.substr(0, bytes.size() - 8)) != stored) return nullptr;  // torn or edited
  Reader r(bytes.substr(kMagic.size(), bytes.size() - kMagic.size() - 8));
  auto t = std::make_shared<StudyFeatureTables>();
  std::uint64_t version = 0, columns = 0, count = 0;
  if (!r.U64(version) || version != kFormatVersion || !r.String(t->key) || t->key != key) return nullptr;
  if (!r.U64(columns) || columns > 100000) return nullptr;
  t->columns.resize(columns);
  for (std::string& c : t->columns)
    if (!r.String(c)) return nullptr;
  if (!r.U64(count) || count != trials.size()) return nullptr;
  t->trial_ids.resize(count);
  t->values.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t rows = 0;
    if (!r.String(t->trial_ids[i]) || t->trial_ids[i] != trials[i]->info.id || !r.U64(rows) ||
        rows != trials[i]->FrameCount() || rows * columns * 2 * sizeof(double) > r.Left())
      return nullptr;
    for (Eigen::MatrixXd& m : t->values[i]) {
      m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns));
      if (!r.Raw(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double))) return nullptr;
    }
  }
  return r.Left() == 0 ? t : nullptr;
}

// Each study × options is one file of ~0.5 MB per trial-minute; the newest
// kKeptFiles stay, so the folder does not grow without bound.
constexpr std::size_t kKeptFiles = 4;
void Prune(const fs::path& dir) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".features") files.push_back({entry.last_write_time(ec), entry.path()});
  if (files.size() <= kKeptFiles) return;
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = kKeptFiles; i < files.size(); ++i) fs::remove(files[i].second, ec);
}

std::optional<std::string> ReadAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return bytes;
}

}  // namespace

std::string_view ToString(CacheOutcome outcome) {
  switch (outcome) {
    case CacheOutcome::kDisabled:
      return "cache off";
    case CacheOutcome::kHit:
      return "read from the cache";
    case CacheOutcome::kMiss:
      return "computed, cached";
    case CacheOutcome::kRebuilt:
      return "cache was stale or corrupt: computed, cached again";
  }
  return "?";
}

std::string FeatureCacheKey(const study::Study& study, const FeatureOptions& options) {
  Bytes b;
  b.Add(EngineVersion());
  b.Add(kRulesRevision);
  b.Add(study.frame_rate);
  b.Add(scene::SceneToJson(study.scene).dump());
  AddOptions(b, options);
  const std::vector<const study::Trial*> trials = TrialsInOrder(study);
  std::vector<std::uint64_t> digests(trials.size());
  ParallelFor(trials.size(), DefaultThreadCount(),
              [&](std::size_t i, unsigned) { digests[i] = TrialDigest(*trials[i]); });
  for (std::uint64_t d : digests) b.str().append(reinterpret_cast<const char*>(&d), sizeof d);
  return fmt::format("{:016x}", XxHash64(b.str()));
}

fs::path DefaultFeatureCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && *xdg != '\0' && fs::path(xdg).is_absolute()) return fs::path(xdg) / "intentscope" / "features";
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return {};
  return fs::path(home) / ".cache" / "intentscope" / "features";
}

std::shared_ptr<const StudyFeatureTables> LoadOrComputeStudyFeatures(
    const study::Study& study, const StudyFeaturesOptions& options, const fs::path& cacheDir,
    const ProgressCallback& progress, const std::atomic<bool>* cancel, CacheOutcome* outcome) {
  const std::vector<const study::Trial*> trials = TrialsInOrder(study);
  const std::string key = cacheDir.empty() ? std::string() : FeatureCacheKey(study, options.features);
  const fs::path file = cacheDir.empty() ? fs::path() : cacheDir / (key + ".features");
  CacheOutcome result = CacheOutcome::kDisabled;
  if (!cacheDir.empty()) {
    std::error_code ec;
    if (fs::exists(file, ec)) {
      if (const auto bytes = ReadAll(file)) {
        if (auto cached = Deserialize(*bytes, key, trials)) {
          if (outcome != nullptr) *outcome = CacheOutcome::kHit;
          if (progress) progress(trials.size(), trials.size());
          return cached;
        }
      }
      result = CacheOutcome::kRebuilt;
    } else {
      result = CacheOutcome::kMiss;
    }
  }
  StudyFeaturesOptions both = options;
  both.tpa_hands = nullptr;
  BothHandsFeatures computed = ComputeStudyFeaturesBothHands(study, both, progress, cancel);
  if (computed.cancelled) return nullptr;
  auto tables = std::make_shared<StudyFeatureTables>();
  tables->key = key;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (tables->columns.empty()) tables->columns = computed.tables[i][0].columns;
    tables->trial_ids.push_back(trials[i]->info.id);
    tables->values.push_back({std::move(computed.tables[i][0].values), std::move(computed.tables[i][1].values)});
  }
  if (!cacheDir.empty()) {
    try {
      fs::create_directories(cacheDir);
      WriteFileAtomically(file, Serialize(*tables));
      Prune(cacheDir);
    } catch (const std::exception&) {
      result = CacheOutcome::kDisabled;  // a read-only or full cache folder only costs the next run's time
    }
  }
  if (outcome != nullptr) *outcome = result;
  return tables;
}

}  // namespace intentscope::features
