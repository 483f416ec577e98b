#include "widgets/playback/playback_clock.h"

#include <QSignalSpy>
#include <gtest/gtest.h>

#include "tests/widgets/test_study.h"

namespace intentscope::widgets {
namespace {

// The clock reads a fake wall clock, advanced by hand: exact, no sleeping.
class PlaybackClockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    loaded_ = testing::MakeTestStudy();
    trial_ = loaded_.study.FindTrial(testing::kFirstTestTrial);
    clock_.setNow([this] { return now_ns_; });
    clock_.setTrial(trial_);
  }
  void Wait(double seconds) {
    now_ns_ += static_cast<std::int64_t>(seconds * 1e9);
    clock_.advance();
  }

  study::LoadedStudy loaded_;
  const study::Trial* trial_ = nullptr;
  std::int64_t now_ns_ = 1'000'000'000;
  PlaybackClock clock_;
};

TEST_F(PlaybackClockTest, FollowsWallClockTimeTimesTheSpeed) {
  clock_.play();
  Wait(0.25);
  EXPECT_NEAR(clock_.time(), 0.25, 1e-9);  // 1× is real time
  clock_.setSpeed(2.0);
  Wait(0.25);
  EXPECT_NEAR(clock_.time(), 0.75, 1e-9);
  clock_.setSpeed(0.1);
  Wait(1.0);
  EXPECT_NEAR(clock_.time(), 0.85, 1e-9);
  // How often advance() runs does not matter: only the elapsed time does.
  for (int i = 0; i < 10; ++i) Wait(0.01);
  EXPECT_NEAR(clock_.time(), 0.86, 1e-9);
}

TEST_F(PlaybackClockTest, PauseFreezesTimeAndStopsAtTheEnd) {
  QSignalSpy playing(&clock_, &PlaybackClock::playingChanged);
  clock_.play();
  Wait(0.5);
  clock_.pause();
  Wait(3.0);
  EXPECT_NEAR(clock_.time(), 0.5, 1e-9);
  clock_.play();
  Wait(5.0);
  EXPECT_DOUBLE_EQ(clock_.time(), testing::kTestTrialSeconds);
  EXPECT_FALSE(clock_.isPlaying());
  EXPECT_EQ(playing.count(), 4);  // play, pause, play, stop at the end
  clock_.play();                  // at the end, play starts over
  EXPECT_DOUBLE_EQ(clock_.time(), 0.0);
}

TEST_F(PlaybackClockTest, StepsSnapToFramesAndSeeksClamp) {
  clock_.stepFrames(1);
  EXPECT_DOUBLE_EQ(clock_.time(), trial_->time[1]);
  clock_.stepFrames(10);
  EXPECT_DOUBLE_EQ(clock_.time(), trial_->time[11]);
  clock_.stepFrames(-100);
  EXPECT_DOUBLE_EQ(clock_.time(), 0.0);
  clock_.seek(1.0 + 0.3 / testing::kTestFrameRate);  // between frames 120 and 121
  clock_.stepFrames(1);
  EXPECT_DOUBLE_EQ(clock_.time(), trial_->time[121]);
  clock_.stepSeconds(0.1);
  EXPECT_NEAR(clock_.time(), trial_->time[121] + 0.1, 1e-12);
  clock_.seek(-4.0);
  EXPECT_DOUBLE_EQ(clock_.time(), 0.0);
  clock_.seek(99.0);
  EXPECT_DOUBLE_EQ(clock_.time(), testing::kTestTrialSeconds);
  clock_.toStart();
  EXPECT_DOUBLE_EQ(clock_.time(), 0.0);
  clock_.toEnd();
  EXPECT_DOUBLE_EQ(clock_.time(), testing::kTestTrialSeconds);
}

TEST_F(PlaybackClockTest, SpeedStaysBetweenATenthAndFourTimes) {
  clock_.setSpeed(100.0);
  EXPECT_DOUBLE_EQ(clock_.speed(), PlaybackClock::kMaxSpeed);
  clock_.setSpeed(0.0);
  EXPECT_DOUBLE_EQ(clock_.speed(), PlaybackClock::kMinSpeed);
}

TEST_F(PlaybackClockTest, SeekingWhilePlayingContinuesFromThere) {
  clock_.play();
  Wait(0.2);
  clock_.seek(1.5);
  Wait(0.1);
  EXPECT_NEAR(clock_.time(), 1.6, 1e-9);
}

}  // namespace
}  // namespace intentscope::widgets
