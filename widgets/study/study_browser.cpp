#include "widgets/study/study_browser.h"

#include <algorithm>

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QPlainTextEdit>
#include <QSignalBlocker>
#include <QToolButton>
#include <QTreeView>
#include <QVBoxLayout>

#include "engine/common/sha256.h"
#include "engine/study/study_io.h"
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
  m_importInfo = new QLabel(this);
  m_importInfo->setObjectName("importInfo");
  m_importInfo->setWordWrap(true);
  m_importToggle = new QToolButton(this);
  m_importToggle->setObjectName("importSummaryToggle");
  m_importToggle->setCheckable(true);
  m_importToggle->setAutoRaise(true);
  m_importToggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_importSummary = new QPlainTextEdit(this);
  m_importSummary->setObjectName("importSummary");
  m_importSummary->setReadOnly(true);
  m_importSummary->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  // Ten lines at most: the tree stays the dock's main part; the rest scrolls.
  m_importSummary->setMaximumHeight(m_importSummary->fontMetrics().lineSpacing() * 10 +
                                    2 * m_importSummary->frameWidth() +
                                    static_cast<int>(2 * m_importSummary->document()->documentMargin()));
  connect(m_importToggle, &QToolButton::toggled, this, &StudyBrowser::refreshImport);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(m_summary);
  layout->addWidget(m_importInfo);
  layout->addWidget(m_importToggle);
  layout->addWidget(m_importSummary);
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
  refreshImport();  // labels.csv may have been saved: whether it is still the derived set
}

void StudyBrowser::setStudyDirectory(const QString& dir) {
  m_directory = dir;
  m_record.reset();
  m_recordError.clear();
  try {
    m_record = importers::ReadImportRecord(dir.toStdString());
  } catch (const std::exception& e) {
    m_recordError = QString::fromUtf8(e.what());
  }
  m_recordStudy = m_model->study();
  {
    const QSignalBlocker blocker(m_importToggle);
    m_importToggle->setChecked(m_record.has_value());
  }
  refreshImport();
}

void StudyBrowser::refreshImport() {
  const bool current = m_model->study() != nullptr && m_recordStudy == m_model->study();
  const bool recorded = current && m_record.has_value();
  m_importInfo->setVisible(recorded || (current && !m_recordError.isEmpty()));
  // isVisible() would be false while the dock is tabbed away or closed: decide from the record.
  const bool hasSummary = recorded && !m_record->summary.empty();
  m_importToggle->setVisible(hasSummary);
  m_importSummary->setVisible(hasSummary && m_importToggle->isChecked());
  if (current && !m_recordError.isEmpty()) {
    m_importInfo->setText(
        tr("<i>This study's import record cannot be read:</i> %1").arg(m_recordError.toHtmlEscaped()));
    m_importInfo->setToolTip(QString());
    return;
  }
  if (!recorded) return;
  const importers::ImportRecord& r = *m_record;
  const QString format = r.format == "hot3d"    ? tr("a HOT3D / Project Aria recording")
                         : r.format == "mapped" ? tr("CSV logs through a mapping file")
                                                : QString::fromStdString(r.format).toHtmlEscaped();
  QString text = tr("Imported from %1.").arg(format) + QLatin1Char(' ');
  if (r.labels_derived) {
    text +=
        tr("<b>Its labels are derived</b> from the data by a rule, not recorded; the label version "
           "“derived” keeps them.");
    std::string now;
    try {
      now = Sha256OfFile(std::filesystem::path(m_directory.toStdString()) / study::kLabelsFileName);
    } catch (const std::exception&) {
      now.clear();  // labels.csv gone: not the derived set
    }
    if (now != r.labels_sha256) text += QLatin1Char(' ') + tr("labels.csv has been changed since the import.");
  } else {
    text += tr("Its labels are the recording's own.");
  }
  m_importInfo->setText(text);
  QString tip = tr("Source: %1\nImported: %2 (engine %3)")
                    .arg(QString::fromStdString(r.source), QString::fromStdString(r.created),
                         QString::fromStdString(r.engine_version));
  if (r.labels_derived) tip += QLatin1Char('\n') + tr("Rule: %1").arg(QString::fromStdString(r.labels_rule));
  m_importInfo->setToolTip(tip);
  const int lines = static_cast<int>(r.summary.size());
  m_importToggle->setText(tr("Import summary (%n line(s))", nullptr, lines));
  m_importToggle->setArrowType(m_importToggle->isChecked() ? Qt::DownArrow : Qt::RightArrow);
  QStringList summary;
  for (const std::string& line : r.summary) summary << QString::fromStdString(line);
  if (m_importSummary->toPlainText() != summary.join(QLatin1Char('\n')))
    m_importSummary->setPlainText(summary.join(QLatin1Char('\n')));
}

void StudyBrowser::refresh() {
  const study::Study* study = m_model->study();
  refreshImport();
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
