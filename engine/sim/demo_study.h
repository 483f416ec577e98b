#pragma once

// The demo study: the simulated study (simulate.h) that the GUI and the CLI
// open when the researcher has not opened recordings of their own. It is
// generated once, on first use, into the user's data directory and loaded
// from there afterwards.

#include <cstdint>
#include <filesystem>

#include "engine/sim/simulate.h"

namespace intentscope::sim {

/// The demo study's fixed seed (documented in docs/SIMULATION.md), so every
/// installation shows the same demo data.
inline constexpr std::uint64_t kDemoSeed = kDefaultSeed;

/// Where the demo study lives: $XDG_DATA_HOME/intentscope/demo-study, or
/// $HOME/.local/share/intentscope/demo-study when XDG_DATA_HOME is unset,
/// empty or not absolute (XDG Base Directory spec). Throws
/// std::runtime_error if neither XDG_DATA_HOME nor HOME is usable.
std::filesystem::path DemoStudyDir();

/// Returns `dir` after making sure it holds a complete demo study for
/// `options` (scene, participants, trials, seed, frame rate): if `dir` has a
/// marker file `.intentscope-demo` naming the same generator version and
/// options, nothing is done. Otherwise the study is generated and saved with
/// study::SaveStudy (labels: study::DefaultLabels) into a fresh sibling
/// directory `<dir>.tmp-<pid>-<n>`, the marker is written last, and the
/// directory is renamed onto `dir` (an out-of-date `dir` is moved aside and
/// removed first), so a half-written demo is never picked up. If another
/// process finishes first, its complete study is kept and ours discarded.
///
/// Throws what SimulateStudy / SaveStudy throw, std::runtime_error on
/// file-system failures.
std::filesystem::path EnsureDemoStudy(const std::filesystem::path& dir, const SimulationOptions& options);

/// EnsureDemoStudy(DemoStudyDir(), default options with the paper's scene
/// from DefaultScenePath() and kDemoSeed).
std::filesystem::path EnsureDemoStudy();

/// Generator version written into the marker; bump it whenever the model
/// changes the generated data, so stale demos are regenerated.
inline constexpr int kSimulatorVersion = 3;

}  // namespace intentscope::sim
