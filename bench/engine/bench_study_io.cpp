// Saving and loading a study of the demo's size (SPEC §3: 10 participants ×
// 4 blocks × 36 trials ≈ 1440 trials of 4–5 s at 120 Hz), generated once by
// the simulator. Target (issue 3): load ≤ 2 s on the 2-core machine.
//
//   build/<dir>/bench/bench_study_io --benchmark_repetitions=3
//
// Reports bytes/s over the study's files (manifest, 4 stream CSVs per trial,
// labels) and frames/s over the aligned frames. Wall-clock time: the work is
// spread over threads.

#include <unistd.h>

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "engine/sim/simulate.h"
#include "engine/study/study_io.h"

namespace {

namespace fs = std::filesystem;
using namespace intentscope;

// The demo study, generated and saved once for all benchmarks.
struct Fixture {
  study::Study study;
  study::Labels labels;
  fs::path dir;
  std::size_t bytes = 0;
  std::size_t frames = 0;

  Fixture() {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene();
    study = sim::SimulateStudy(options);
    labels = study::DefaultLabels(study);
    dir = fs::temp_directory_path() / ("intentscope-bench-study-io-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    study::SaveStudy(study, labels, dir);
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) bytes += e.file_size();
    for (const auto& p : study.participants)
      for (const auto& b : p.blocks)
        for (const auto& t : b.trials) frames += t.FrameCount();
  }
  ~Fixture() { fs::remove_all(dir); }
};

Fixture& Demo() {
  static Fixture fixture;
  return fixture;
}

void Report(benchmark::State& state, const Fixture& f) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.bytes));
  state.counters["MB"] = static_cast<double>(f.bytes) / 1e6;
  state.counters["trials"] = static_cast<double>(f.study.TrialCount());
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * f.frames), benchmark::Counter::kIsRate);
}

void BM_LoadStudy(benchmark::State& state) {
  const Fixture& f = Demo();
  const unsigned threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    study::LoadedStudy loaded = study::LoadStudy(f.dir, {threads});
    benchmark::DoNotOptimize(loaded.study.participants.data());
  }
  Report(state, f);
}
// 0 = all cores (what the GUI and CLI use); 1 = one core.
BENCHMARK(BM_LoadStudy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SaveStudy(benchmark::State& state) {
  const Fixture& f = Demo();
  const fs::path out = f.dir.string() + "-save";
  for (auto _ : state) study::SaveStudy(f.study, f.labels, out);
  fs::remove_all(out);
  Report(state, f);
}
BENCHMARK(BM_SaveStudy)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
