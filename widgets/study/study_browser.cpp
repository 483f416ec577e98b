#include "widgets/study/study_browser.h"

#include <algorithm>

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QSignalBlocker>
#include <QTreeView>
#include <QVBoxLayout>

#include "widgets/study/study_tree_model.h"

namespace intentscope::widgets {

StudyBrowser::StudyBrowser(StudyTreeModel* model, QWidget* parent) : QWidget(parent), m_model(model) {
  m_summary = new QLabel(this);
  m_summary->setObjectName("studySummary");
  m_summary->setWordWrap(true);
  m_tree = new QTreeView(this);
  m_tree->setObjectName("studyTree");
  m_tree->setModel(model);
  m_tree->setUniformRowHeights(true);
  m_tree->setAlternatingRowColors(true);
  m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
  m_tree->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_tree->setTextElideMode(Qt::ElideMiddle);  // a long trial id keeps both ends
  // The trial column takes what the short target and duration columns leave,
  // so all four stay visible at the dock's default width (docs/GUI.md).
  QHeaderView* header = m_tree->header();
  header->setStretchLastSection(false);
  header->setMinimumSectionSize(24);
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  header->setSectionResizeMode(StudyTreeModel::kName, QHeaderView::Stretch);
  m_versions = new QComboBox(this);
  m_versions->setObjectName("labelVersionBox");
  m_versions->setToolTip(
      tr("The label set being edited: the study's labels.csv or a version saved with "
         "File → Save Labels As Version… (labels/<name>.csv). Training records it."));
  m_versions->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_versions->setMinimumContentsLength(8);
  auto* versionLabel = new QLabel(tr("&Labels:"), this);
  versionLabel->setBuddy(m_versions);
  auto* versionRow = new QHBoxLayout;
  versionRow->addWidget(versionLabel);
  versionRow->addWidget(m_versions, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(m_summary);
  layout->addLayout(versionRow);
  layout->addWidget(m_tree, 1);
  setLabelVersions({QString()}, QString());
  connect(m_versions, &QComboBox::activated, this,
          [this](int index) { emit labelVersionChosen(m_versions->itemData(index).toString()); });

  connect(m_tree->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    const QString id = m_model->data(current, StudyTreeModel::TrialIdRole).toString();
    if (!id.isEmpty()) emit trialSelected(id);
  });
  connect(model, &QAbstractItemModel::modelReset, this, &StudyBrowser::refresh);
  refresh();
}

bool StudyBrowser::selectTrial(const QString& id) {
  const QModelIndex index = m_model->indexOfTrial(id);
  if (!index.isValid()) return false;
  m_tree->expand(index.parent().parent());
  m_tree->expand(index.parent());
  m_tree->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  m_tree->scrollTo(index, QAbstractItemView::PositionAtCenter);  // with its neighbours in view
  return true;
}

void StudyBrowser::setLabelVersions(const QStringList& versions, const QString& active) {
  const QSignalBlocker blocker(m_versions);
  m_versions->clear();
  for (const QString& v : versions) m_versions->addItem(v.isEmpty() ? QStringLiteral("labels.csv") : v, v);
  m_versions->setCurrentIndex(std::max(0, m_versions->findData(active)));
}

void StudyBrowser::refresh() {
  const study::Study* study = m_model->study();
  if (study == nullptr) {
    m_summary->setText(tr("No study open (File → Open Study…)"));
    return;
  }
  m_summary->setText(tr("<b>%1</b>: %2 participants, %3 trials, %4 Hz")
                         .arg(QString::fromStdString(study->name).toHtmlEscaped())
                         .arg(study->participants.size())
                         .arg(study->TrialCount())
                         .arg(QLocale().toString(study->frame_rate)) +
                     (study->scene.placeables().empty()
                          ? tr("<br><i>No placeable object in the scene: place intentions are not estimated.</i>")
                          : QString()));
  // Participants and blocks name themselves across the whole row.
  for (int p = 0; p < m_model->rowCount(); ++p) {
    const QModelIndex participant = m_model->index(p, 0);
    m_tree->setFirstColumnSpanned(p, {}, true);
    for (int b = 0; b < m_model->rowCount(participant); ++b) m_tree->setFirstColumnSpanned(b, participant, true);
  }
  m_tree->expandToDepth(0);
}

}  // namespace intentscope::widgets
