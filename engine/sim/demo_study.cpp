#include "engine/sim/demo_study.h"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

#include "engine/study/labels.h"
#include "engine/study/study_io.h"

namespace intentscope::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkerFile = ".intentscope-demo";

std::string Marker(const SimulationOptions& o) {
  return fmt::format(
      "intentscope simulated demo study\nsimulator_version {}\nscene {}\nparticipants {}\n"
      "trials_per_block {}\nseed {}\nframe_rate {}\n",
      kSimulatorVersion, o.scene.name(), o.participants, o.trials_per_block, o.seed, o.frame_rate);
}

bool IsComplete(const fs::path& dir, const std::string& marker) {
  std::ifstream in(dir / kMarkerFile, std::ios::binary);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  return text.str() == marker && fs::exists(dir / study::kManifestFileName);
}

fs::path UniqueSibling(const fs::path& dir, const char* tag) {
  static std::atomic<unsigned> counter{0};
  return dir.parent_path() / fmt::format("{}.{}-{}-{}", dir.filename().string(), tag, ::getpid(), counter++);
}

}  // namespace

fs::path DemoStudyDir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "intentscope" / "demo-study";
  const char* home = std::getenv("HOME");
  if (!home || !*home) throw std::runtime_error("cannot locate the demo study: neither XDG_DATA_HOME nor HOME is set");
  return fs::path(home) / ".local" / "share" / "intentscope" / "demo-study";
}

fs::path EnsureDemoStudy(const fs::path& dir, const SimulationOptions& options) {
  const std::string marker = Marker(options);
  if (IsComplete(dir, marker)) return dir;
  fs::create_directories(dir.parent_path());
  const fs::path tmp = UniqueSibling(dir, "tmp");
  try {
    const study::Study study = SimulateStudy(options);
    study::SaveStudy(study, study::DefaultLabels(study), tmp);
    std::ofstream out(tmp / kMarkerFile, std::ios::binary | std::ios::trunc);
    out << marker;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", (tmp / kMarkerFile).string()));
    if (IsComplete(dir, marker)) {  // someone else finished meanwhile
      fs::remove_all(tmp);
      return dir;
    }
    if (fs::exists(dir)) {
      const fs::path old = UniqueSibling(dir, "old");
      fs::rename(dir, old);
      fs::remove_all(old);
    }
    std::error_code ec;
    fs::rename(tmp, dir, ec);
    if (ec) {
      if (IsComplete(dir, marker)) {  // lost a race to an identical study
        fs::remove_all(tmp);
        return dir;
      }
      throw std::runtime_error(fmt::format("cannot move {} to {}: {}", tmp.string(), dir.string(), ec.message()));
    }
  } catch (...) {
    std::error_code ignore;
    fs::remove_all(tmp, ignore);
    throw;
  }
  return dir;
}

fs::path EnsureDemoStudy() {
  SimulationOptions options;
  options.scene = LoadDefaultScene();
  options.seed = kDemoSeed;
  return EnsureDemoStudy(DemoStudyDir(), options);
}

}  // namespace intentscope::sim
