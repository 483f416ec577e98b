#pragma once

#include <cstdint>
#include <functional>

#include <QObject>
#include <QTimer>

#include "engine/study/study.h"

namespace intentscope::widgets {

/// The replay's time cursor (trial time, s) and its transport: play/pause,
/// speed, frame and time steps, seeking. While playing, the time follows the
/// elapsed wall-clock time times the speed (not the number of timer ticks), so
/// 1× is real time however often the GUI manages to repaint; ticks only decide
/// how often timeChanged is emitted (about every 8 ms). Playback stops at the
/// trial's end.
class PlaybackClock : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 4.0;
  /// Monotonic nanoseconds; replaceable so tests can drive time exactly.
  using Now = std::function<std::int64_t()>;

  explicit PlaybackClock(QObject* parent = nullptr);

  /// The trial whose timeline the clock runs over (frame steps snap to its
  /// frames); pauses and moves to the first frame. nullptr stops the clock.
  void setTrial(const study::Trial* trial);
  void setNow(Now now) { m_now = std::move(now); }

  double time() const { return m_time; }
  double start() const { return m_start; }
  double end() const { return m_end; }
  double speed() const { return m_speed; }
  bool isPlaying() const { return m_playing; }

 public slots:
  void play();
  void pause();
  void togglePlay();
  /// Clamped to [start, end]; keeps playing from there if playing.
  void seek(double seconds);
  /// Moves `frames` frames from the current one (snapping to the timeline).
  void stepFrames(int frames);
  void stepSeconds(double seconds);
  void toStart() { seek(m_start); }
  void toEnd() { seek(m_end); }
  /// Clamped to [kMinSpeed, kMaxSpeed].
  void setSpeed(double speed);
  /// Advances the time from the wall clock (the timer calls it while playing).
  void advance();

 signals:
  void timeChanged(double seconds);
  void playingChanged(bool playing);
  void speedChanged(double speed);

 private:
  void setTime(double seconds);
  void restartAnchor();

  const study::Trial* m_trial = nullptr;
  double m_time = 0.0;
  double m_start = 0.0;
  double m_end = 0.0;
  double m_speed = 1.0;
  bool m_playing = false;
  double m_anchorTime = 0.0;    ///< trial time at the anchor
  std::int64_t m_anchorNs = 0;  ///< wall clock at the anchor
  Now m_now;
  QTimer m_timer;
};

}  // namespace intentscope::widgets
