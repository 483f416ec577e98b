# The desktop tool's benchmarks, headless (docs/PERFORMANCE.md, "GUI"); each
# has its own main (a QApplication around Google Benchmark).
foreach(name bench_analysis bench_gl_composition bench_label_drag bench_open_demo bench_replay bench_seek)
  intentscope_add_bench(${name}.cpp LIBS intentscope::widgets)
endforeach()
# bench_analysis times `intentscope-cli evaluate` beside the in-app evaluation.
target_compile_definitions(bench_analysis PRIVATE INTENTSCOPE_CLI="$<TARGET_FILE:intentscope-cli>")
add_dependencies(bench_analysis intentscope-cli)
