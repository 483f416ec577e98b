#include "widgets/replay/hand_selector.h"

#include <algorithm>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>

namespace intentscope::widgets {
namespace {
// Combo box rows, in this order.
constexpr HandSelection kRows[] = {HandSelection::kActing, HandSelection::kLeft, HandSelection::kRight};
}  // namespace

HandSelector::HandSelector(QWidget* parent) : QWidget(parent), m_box(new QComboBox(this)) {
  m_box->setObjectName("handSelectorBox");
  m_box->addItems({tr("Acting"), tr("Left"), tr("Right")});
  m_box->setToolTip(
      tr("The hand whose TPA, GS, log-likelihoods and predicted paths are shown. "
         "Acting: the hand of the labeled segment under the time cursor, "
         "else the block's picking hand."));
  m_box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  auto* label = new QLabel(tr("&Hand:"), this);
  label->setBuddy(m_box);
  layout->addWidget(label);
  layout->addWidget(m_box);
  layout->addStretch(1);
  connect(m_box, &QComboBox::currentIndexChanged, this, [this](int row) {
    if (row >= 0) emit selectionChanged(kRows[row]);
  });
}

HandSelection HandSelector::selection() const { return kRows[std::max(0, m_box->currentIndex())]; }

void HandSelector::setSelection(HandSelection selection) {
  for (int row = 0; row < 3; ++row)
    if (kRows[row] == selection) m_box->setCurrentIndex(row);
}

void HandSelector::setShownHand(Hand hand) {
  m_box->setItemText(0, hand == Hand::kLeft ? tr("Acting (left)") : tr("Acting (right)"));
}

}  // namespace intentscope::widgets
