# The desktop tool's benchmarks, headless (docs/PERFORMANCE.md, "GUI"); each
# has its own main (a QApplication around Google Benchmark).
foreach(name bench_gl_composition bench_label_drag bench_open_demo bench_replay bench_seek)
  intentscope_add_bench(${name}.cpp LIBS intentscope::widgets)
endforeach()
