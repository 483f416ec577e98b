// Dragging a segment boundary (issue 19 target: ≤ 16 ms per mouse move) on
// the demo study's first trial, features and scores shown: each iteration
// sends one mouse move to the segment track with the left button held and
// repaints the track synchronously; the time is the move's handling plus
// that paint. The document (and so the features, scores and timeline
// bands) must not change until the release: the counters report how often
// it and the session's analysis changed during the drag (both 0 expected).

#include <QMouseEvent>

#include "bench/widgets/bench_support.h"
#include "widgets/labeling/label_document.h"
#include "widgets/labeling/segment_track.h"

namespace {

using intentscope::bench::OpenDemoWindow;
using intentscope::bench::Quantile;
using intentscope::widgets::SegmentTrack;

void Send(QWidget* widget, QEvent::Type type, QPoint pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
  QMouseEvent event(type, pos, widget->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(widget, &event);
}

void BM_DragBoundary(benchmark::State& state) {
  auto window = OpenDemoWindow();
  if (!window) {
    state.SkipWithError("cannot open the demo study");
    return;
  }
  SegmentTrack* track = window->segmentTrack();
  if (track->segments().empty()) {
    state.SkipWithError("the first trial has no segment");
    return;
  }
  int documentChanges = 0, analysisChanges = 0;
  QObject::connect(window->session()->labelDocument(), &intentscope::widgets::LabelDocument::changed,
                   [&] { ++documentChanges; });
  QObject::connect(window->session(), &intentscope::widgets::ReplaySession::analysisChanged,
                   [&] { ++analysisChanges; });
  const QRect segment = track->segmentRect(0);
  const QPoint press(segment.left() + segment.width(), segment.center().y());  // its end boundary
  Send(track, QEvent::MouseButtonPress, press, Qt::LeftButton, Qt::LeftButton);
  std::vector<double> millis;
  int step = 0;
  for (auto _ : state) {
    // Back and forth over ±40 px, so the preview keeps changing.
    const int dx = (step++ % 40) - 20;
    QElapsedTimer timer;
    timer.start();
    Send(track, QEvent::MouseMove, press + QPoint(2 * dx + (dx == 0 ? 3 : 0), 0), Qt::NoButton, Qt::LeftButton);
    track->repaint();
    millis.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    state.SetIterationTime(millis.back() * 1e-3);
  }
  state.counters["median_ms"] = Quantile(millis, 0.5);
  state.counters["p95_ms"] = Quantile(millis, 0.95);
  state.counters["max_ms"] = Quantile(millis, 1.0);
  state.counters["document_changes_during_drag"] = documentChanges;
  state.counters["analysis_changes_during_drag"] = analysisChanges;
  Send(track, QEvent::MouseButtonRelease, press, Qt::LeftButton, Qt::NoButton);
}
BENCHMARK(BM_DragBoundary)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(400);

}  // namespace

int main(int argc, char** argv) { return intentscope::bench::RunBenchmarks(argc, argv); }
