#pragma once

#include <QWidget>

#include "engine/common/hand.h"
#include "widgets/replay/hand_selection.h"

class QComboBox;

namespace intentscope::widgets {

/// "Hand: [Acting (right) ▾]" above the timelines: which hand's features,
/// scores and motion overlay are shown. A thin view: it reports the choice
/// and shows the hand that "Acting" currently means.
class HandSelector : public QWidget {
  Q_OBJECT

 public:
  explicit HandSelector(QWidget* parent = nullptr);

  QComboBox* comboBox() const { return m_box; }
  HandSelection selection() const;
  void setSelection(HandSelection selection);
  /// The hand shown now, named in the "Acting" entry.
  void setShownHand(Hand hand);

 signals:
  void selectionChanged(intentscope::widgets::HandSelection selection);

 private:
  QComboBox* m_box;
};

}  // namespace intentscope::widgets
