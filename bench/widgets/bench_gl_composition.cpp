// Why the 3D view is a native GL window on software rasterizers (docs/GUI.md,
// "3D view"): the frame time of an *empty* GL view — a clear, nothing drawn —
// 728×932 pixels in a 1600×1000 window, as a QOpenGLWidget (Qt composes the
// whole window with it on every frame) and as a QOpenGLWindow in a window
// container (it presents only its own pixels). Two ways to keep a
// QOpenGLWidget are measured too: a QOpenGLWidget made native itself, and one
// inside a native child widget (which limits Qt's composition to that child's
// pixels). Frames are requested back to back; the interval between
// frameSwapped signals is the frame time.

#include <QHBoxLayout>
#include <QLabel>
#include <QOpenGLFunctions>
#include <QOpenGLWidget>
#include <QOpenGLWindow>

#include "bench/widgets/bench_support.h"

namespace {

using intentscope::bench::Quantile;

template <typename Base>
class EmptyGl : public Base, protected QOpenGLFunctions {
 protected:
  void initializeGL() override { initializeOpenGLFunctions(); }
  void paintGL() override {
    glClearColor(0.16f, 0.17f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
};

/// Runs `frames` back-to-back frames of `gl` (embedded by `widget` in a
/// 1600×1000 window beside two labels) and reports the frame times.
template <typename Gl>
void Measure(benchmark::State& state, Gl* gl, QWidget* widget) {
  QWidget window;
  window.resize(1600, 1000);
  auto* layout = new QHBoxLayout(&window);
  auto* left = new QLabel(QStringLiteral("left"));
  layout->addWidget(left, 1);
  widget->setFixedSize(728, 932);
  layout->addWidget(widget);
  layout->addWidget(new QLabel(QStringLiteral("right")), 1);
  intentscope::bench::ShowAndWait(window);
  std::vector<double> intervals;
  QElapsedTimer timer;
  int frames = 0;
  QObject::connect(gl, &Gl::frameSwapped, [&] {
    if (frames++ > 0) intervals.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    timer.restart();
    left->setText(QString::number(frames));  // a widget changes too, as in a replay
    gl->update();
  });
  for (auto _ : state) {
    intervals.clear();
    frames = 0;
    gl->update();
    while (frames < 150) QApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  state.counters["median_frame_ms"] = Quantile(intervals, 0.5);
  state.counters["p95_frame_ms"] = Quantile(intervals, 0.95);
}

void BM_EmptyQOpenGLWidget(benchmark::State& state) {
  auto* gl = new EmptyGl<QOpenGLWidget>;
  Measure(state, static_cast<QOpenGLWidget*>(gl), gl);
}
BENCHMARK(BM_EmptyQOpenGLWidget)->Unit(benchmark::kSecond)->Iterations(1);

void BM_EmptyQOpenGLWidgetInNativeChild(benchmark::State& state) {
  auto* gl = new EmptyGl<QOpenGLWidget>;
  auto* holder = new QWidget;
  holder->setAttribute(Qt::WA_NativeWindow);
  auto* layout = new QHBoxLayout(holder);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(gl);
  Measure(state, static_cast<QOpenGLWidget*>(gl), holder);
}
BENCHMARK(BM_EmptyQOpenGLWidgetInNativeChild)->Unit(benchmark::kSecond)->Iterations(1);

void BM_EmptyNativeQOpenGLWidget(benchmark::State& state) {
  auto* gl = new EmptyGl<QOpenGLWidget>;
  gl->setAttribute(Qt::WA_NativeWindow);
  Measure(state, static_cast<QOpenGLWidget*>(gl), gl);
}
BENCHMARK(BM_EmptyNativeQOpenGLWidget)->Unit(benchmark::kSecond)->Iterations(1);

void BM_EmptyQOpenGLWindowInContainer(benchmark::State& state) {
  auto* gl = new EmptyGl<QOpenGLWindow>;
  Measure(state, static_cast<QOpenGLWindow*>(gl), QWidget::createWindowContainer(gl));
}
BENCHMARK(BM_EmptyQOpenGLWindowInContainer)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
