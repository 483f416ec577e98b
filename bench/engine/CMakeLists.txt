# The engine's benchmarks (docs/PERFORMANCE.md has what each measures).
foreach(name bench_aoi bench_features bench_hmm bench_intent bench_retrain bench_scene bench_simulate bench_study_io bench_tpa)
  intentscope_add_bench(${name}.cpp LIBS intentscope::engine benchmark::benchmark_main)
endforeach()
# Mapped-CSV import throughput (issue 21): writes its input with the tests' Unity-layout helper.
intentscope_add_bench(bench_import.cpp LIBS intentscope::engine fmt::fmt nlohmann_json::nlohmann_json benchmark::benchmark_main)
