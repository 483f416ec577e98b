# The engine's benchmarks (docs/PERFORMANCE.md has what each measures).
foreach(name bench_aoi bench_features bench_hmm bench_intent bench_scene bench_simulate bench_study_io bench_tpa)
  intentscope_add_bench(${name}.cpp LIBS intentscope::engine benchmark::benchmark_main)
endforeach()
