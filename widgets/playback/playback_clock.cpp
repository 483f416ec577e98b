#include "widgets/playback/playback_clock.h"

#include <algorithm>
#include <chrono>

#include "widgets/playback/trial_time.h"

namespace intentscope::widgets {

PlaybackClock::PlaybackClock(QObject* parent) : QObject(parent) {
  m_now = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  m_timer.setTimerType(Qt::PreciseTimer);
  m_timer.setInterval(8);
  connect(&m_timer, &QTimer::timeout, this, &PlaybackClock::advance);
}

void PlaybackClock::setTrial(const study::Trial* trial) {
  pause();
  m_trial = trial;
  m_start = trial != nullptr ? trialStart(*trial) : 0.0;
  m_end = trial != nullptr ? trialEnd(*trial) : 0.0;
  m_time = m_start;
  emit timeChanged(m_time);  // even when the new trial starts where the old one was
}

void PlaybackClock::play() {
  if (m_playing || m_trial == nullptr) return;
  if (m_time >= m_end) setTime(m_start);  // play at the end starts over, as media players do
  m_playing = true;
  restartAnchor();
  m_timer.start();
  emit playingChanged(true);
}

void PlaybackClock::pause() {
  if (!m_playing) return;
  advance();
  m_playing = false;
  m_timer.stop();
  emit playingChanged(false);
}

void PlaybackClock::togglePlay() { m_playing ? pause() : play(); }

void PlaybackClock::seek(double seconds) {
  setTime(std::clamp(seconds, m_start, m_end));
  restartAnchor();
}

void PlaybackClock::stepFrames(int frames) {
  if (m_trial == nullptr || m_trial->FrameCount() == 0) return;
  const auto last = static_cast<long>(m_trial->FrameCount()) - 1;
  const long frame = std::clamp(static_cast<long>(frameAtTime(*m_trial, m_time)) + frames, 0L, last);
  seek(m_trial->time[static_cast<std::size_t>(frame)]);
}

void PlaybackClock::stepSeconds(double seconds) { seek(m_time + seconds); }

void PlaybackClock::setSpeed(double speed) {
  const double clamped = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (clamped == m_speed) return;
  advance();
  m_speed = clamped;
  restartAnchor();
  emit speedChanged(m_speed);
}

void PlaybackClock::advance() {
  if (!m_playing) return;
  const double elapsed = static_cast<double>(m_now() - m_anchorNs) * 1e-9;
  const double t = m_anchorTime + elapsed * m_speed;
  if (t >= m_end) {
    setTime(m_end);
    m_playing = false;
    m_timer.stop();
    emit playingChanged(false);
    return;
  }
  setTime(t);
}

void PlaybackClock::setTime(double seconds) {
  if (seconds == m_time) return;
  m_time = seconds;
  emit timeChanged(m_time);
}

void PlaybackClock::restartAnchor() {
  m_anchorTime = m_time;
  m_anchorNs = m_now();
}

}  // namespace intentscope::widgets
