// Importing CSV logs through a mapping file (issue 21): a simulated study of
// 2 participants × 4 blocks × 36 trials written out as a Unity-style log
// (tests/engine/importers/unity_layout.h: millimetres, degrees, quaternions
// x y z w, left-handed y up) and read back. Target: ≥ 100 MB/s of input on
// the 2-core machine.
//
//   build/release/bench/bench_import --benchmark_repetitions=3
//
// BM_ReadMappedCsv: parse, convert and align into memory (bytes/s over the
// log's CSV files); BM_ImportMappedCsv: the same and the study written
// atomically into a new folder (SaveStudy's staging folder, one syncfs,
// rename); BM_ReimportMappedCsv: over the study of the previous iteration,
// which is exchanged and then removed (1,150 unlinks).

#include <unistd.h>

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "engine/importers/mapped_csv.h"
#include "engine/sim/simulate.h"
#include "tests/engine/importers/unity_layout.h"

namespace {

namespace fs = std::filesystem;
using namespace intentscope;

struct Fixture {
  fs::path dir;
  fs::path mapping;
  std::size_t bytes = 0;
  std::size_t frames = 0;

  Fixture() {
    sim::SimulationOptions options;
    options.scene = sim::LoadDefaultScene();
    options.participants = 2;
    const study::Study study = sim::SimulateStudy(options);
    dir = fs::temp_directory_path() / ("intentscope-bench-import-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    mapping = testing::WriteUnityLayout(study, dir);
    for (const auto& e : fs::recursive_directory_iterator(dir / "logs"))
      if (e.is_regular_file()) bytes += e.file_size();
    for (const auto& p : study.participants)
      for (const auto& b : p.blocks)
        for (const auto& t : b.trials) frames += t.FrameCount();
  }
  ~Fixture() { fs::remove_all(dir); }
};

Fixture& Log() {
  static Fixture fixture;
  return fixture;
}

void Report(benchmark::State& state, const Fixture& f) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * f.bytes));
  state.counters["MB"] = static_cast<double>(f.bytes) / 1e6;
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * f.frames), benchmark::Counter::kIsRate);
}

void BM_ReadMappedCsv(benchmark::State& state) {
  const Fixture& f = Log();
  importers::MappedCsvOptions options;
  options.threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    importers::ImportedStudy s = importers::ReadMappedCsv(f.mapping, options);
    benchmark::DoNotOptimize(s.study.participants.data());
  }
  Report(state, f);
}
// 0 = all cores (what the CLI uses); 1 = one core.
BENCHMARK(BM_ReadMappedCsv)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ImportMappedCsv(benchmark::State& state) {
  const Fixture& f = Log();
  const fs::path out = f.dir.string() + "-study";
  for (auto _ : state) {
    importers::ImportMappedCsv(f.mapping, out);
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
  }
  Report(state, f);
}
BENCHMARK(BM_ImportMappedCsv)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReimportMappedCsv(benchmark::State& state) {
  const Fixture& f = Log();
  const fs::path out = f.dir.string() + "-study";
  importers::WriteOptions write;
  write.overwrite = true;
  importers::ImportMappedCsv(f.mapping, out, {}, write);
  for (auto _ : state) importers::ImportMappedCsv(f.mapping, out, {}, write);
  fs::remove_all(out);
  Report(state, f);
}
BENCHMARK(BM_ReimportMappedCsv)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
