#include "widgets/playback/playback_bar.h"

#include <cmath>

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>

#include "widgets/playback/playback_clock.h"

namespace intentscope::widgets {
namespace {
constexpr int kSliderStepsPerSecond = 1000;  // the slider counts milliseconds

/// A slider whose track jumps to the clicked time, as media players do (a
/// plain QSlider steps one page towards the click), and then drags on.
class SeekSlider : public QSlider {
 public:
  using QSlider::QSlider;

 protected:
  void mousePressEvent(QMouseEvent* event) override {
    if (event->button() == Qt::LeftButton && maximum() > minimum()) {
      QStyleOptionSlider option;
      initStyleOption(&option);
      const QRect handle = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
      const QPoint at = event->position().toPoint();
      if (!handle.contains(at)) {
        const QRect groove = style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, this);
        const bool horizontal = orientation() == Qt::Horizontal;
        const int length = horizontal ? handle.width() : handle.height();
        const int start = horizontal ? groove.x() : groove.y();
        const int span = (horizontal ? groove.width() : groove.height()) - length;
        const int position = (horizontal ? at.x() : at.y()) - start - length / 2;
        setValue(QStyle::sliderValueFromPosition(minimum(), maximum(), position, span, option.upsideDown));
      }
    }
    // The handle is under the cursor now: the press grabs it, so a drag goes on from here.
    QSlider::mousePressEvent(event);
  }
};
}  // namespace

PlaybackBar::PlaybackBar(PlaybackClock* clock, QWidget* parent) : QWidget(parent), m_clock(clock) {
  m_play = new QToolButton(this);
  m_play->setObjectName("playButton");
  m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  m_play->setToolTip(tr("Play / pause (Space)"));
  m_play->setFocusPolicy(Qt::NoFocus);
  m_slider = new SeekSlider(Qt::Horizontal, this);
  m_slider->setObjectName("scrubSlider");
  m_slider->setFocusPolicy(Qt::NoFocus);
  // The main window never lets a dock squeeze the slider below this.
  m_slider->setMinimumWidth(kMinimumSliderWidth);
  m_readout = new QLabel(this);
  m_readout->setObjectName("timeReadout");
  // Room for the longest readout (digits have one width), so it never jitters.
  m_readout->setMinimumWidth(m_readout->fontMetrics().horizontalAdvance(formatReadout(88.888, 88.888)) + 4);
  m_readout->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  m_speed = new QDoubleSpinBox(this);
  m_speed->setObjectName("speedBox");
  m_speed->setRange(PlaybackClock::kMinSpeed, PlaybackClock::kMaxSpeed);
  m_speed->setSingleStep(0.1);
  m_speed->setDecimals(1);
  m_speed->setSuffix(QStringLiteral("×"));
  m_speed->setValue(clock->speed());
  m_speed->setToolTip(tr("Replay speed"));
  // A spin box takes letters, Delete and Ctrl+Z as text: it must not hold the
  // keyboard at start-up (the label keys would not reach the labels), and it
  // hands the keyboard back once the speed is typed.
  m_speed->setFocusPolicy(Qt::ClickFocus);
  connect(m_speed, &QAbstractSpinBox::editingFinished, m_speed, [this] { m_speed->clearFocus(); });

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->addWidget(m_play);
  layout->addWidget(m_slider, 1);
  layout->addWidget(m_readout);
  layout->addWidget(new QLabel(tr("Speed"), this));
  layout->addWidget(m_speed);

  connect(m_play, &QToolButton::clicked, clock, &PlaybackClock::togglePlay);
  connect(m_slider, &QSlider::valueChanged, this, [this](int value) {
    if (!m_updatingSlider) m_clock->seek(static_cast<double>(value) / kSliderStepsPerSecond);
  });
  connect(m_speed, &QDoubleSpinBox::valueChanged, clock, &PlaybackClock::setSpeed);
  connect(clock, &PlaybackClock::speedChanged, this, [this](double speed) {
    if (std::abs(m_speed->value() - speed) > 1e-9) m_speed->setValue(speed);
  });
  connect(clock, &PlaybackClock::playingChanged, this, [this](bool playing) {
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  connect(clock, &PlaybackClock::timeChanged, this, &PlaybackBar::syncTime);
  syncRange();
}

void PlaybackBar::syncRange() {
  m_updatingSlider = true;
  m_slider->setRange(static_cast<int>(std::lround(m_clock->start() * kSliderStepsPerSecond)),
                     static_cast<int>(std::lround(m_clock->end() * kSliderStepsPerSecond)));
  m_updatingSlider = false;
}

void PlaybackBar::syncTime(double seconds) {
  syncRange();
  m_updatingSlider = true;
  m_slider->setValue(static_cast<int>(std::lround(seconds * kSliderStepsPerSecond)));
  m_updatingSlider = false;
  m_readout->setText(formatReadout(seconds, m_clock->end()));
}

QString PlaybackBar::formatReadout(double seconds, double end) {
  const QLocale locale;
  return tr("%1 / %2 s").arg(locale.toString(seconds, 'f', 3), locale.toString(end, 'f', 3));
}

}  // namespace intentscope::widgets
