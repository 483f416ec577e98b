#include "widgets/analysis/compare_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

namespace intentscope::widgets {
namespace {

using Kind = CompareChoice::Kind;

// An entry's data: its kind and, for a cross-validation, the label version.
QVariant entry(Kind kind, const QString& version = {}) {
  return QStringList{QString::number(static_cast<int>(kind)), version};
}
Kind kindOf(const QVariant& data) { return static_cast<Kind>(data.toStringList().value(0).toInt()); }

}  // namespace

CompareDialog::CompareDialog(const Offer& offer, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Compare"));
  auto* row = new QHBoxLayout;
  for (int s = 0; s < 2; ++s) {
    SideWidgets& w = m_sides[static_cast<std::size_t>(s)];
    w.box = new QGroupBox(s == 0 ? tr("A (before)") : tr("B (after)"), this);
    w.what = new QComboBox(w.box);
    w.what->setObjectName(s == 0 ? "compareWhatA" : "compareWhatB");
    if (!offer.currentModel.isEmpty())
      w.what->addItem(tr("Current model: %1").arg(offer.currentModel), entry(Kind::kCurrentModel));
    if (!offer.previousModel.isEmpty())
      w.what->addItem(tr("Previous model: %1").arg(offer.previousModel), entry(Kind::kPreviousModel));
    w.what->addItem(tr("Model file…"), entry(Kind::kModelFile));
    w.what->addItem(tr("Cross-validation of the labels as edited"), entry(Kind::kCrossValidation));
    for (const QString& v : offer.labelVersions)
      w.what->addItem(tr("Cross-validation of label version “%1”").arg(v), entry(Kind::kCrossValidation, v));
    w.window = new QDoubleSpinBox(w.box);
    w.window->setRange(0.05, 3.0);
    w.window->setSingleStep(0.05);
    w.window->setDecimals(2);
    w.window->setSuffix(tr(" s"));
    w.window->setValue(intent::kDefaultWindowS);
    w.scoring = new QComboBox(w.box);
    for (intent::Scoring rule : {intent::Scoring::kLikelihoodRatio, intent::Scoring::kLikelihood})
      w.scoring->addItem(QString::fromUtf8(intent::ToString(rule).data()), static_cast<int>(rule));
    auto* form = new QFormLayout(w.box);
    form->addRow(tr("&Evaluate:"), w.what);
    form->addRow(tr("&Window Δt:"), w.window);
    form->addRow(tr("Scoring &rule:"), w.scoring);
    row->addWidget(w.box);
    connect(w.what, &QComboBox::activated, this, [this, s] { whatChanged(s); });
    connect(w.what, &QComboBox::currentIndexChanged, this, [this, s] {
      const bool cv = kindOf(m_sides[static_cast<std::size_t>(s)].what->currentData()) == Kind::kCrossValidation;
      m_sides[static_cast<std::size_t>(s)].window->setEnabled(cv);
      m_sides[static_cast<std::size_t>(s)].scoring->setEnabled(cv);
    });
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Compare"));
  connect(buttons, &QDialogButtonBox::accepted, this, &CompareDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &CompareDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(buttons);

  // After a retrain the question is what it changed: previous → current.
  if (!select(0, Kind::kPreviousModel)) select(0, Kind::kCrossValidation, offer.labelVersions.value(0));
  if (!select(1, Kind::kCurrentModel)) select(1, Kind::kCrossValidation);
}

bool CompareDialog::select(int side, Kind kind, const QString& version) {
  QComboBox* what = m_sides[static_cast<std::size_t>(side)].what;
  const int index = what->findData(entry(kind, version));
  if (index < 0) return false;
  what->setCurrentIndex(index);
  emit what->currentIndexChanged(index);
  return true;
}

void CompareDialog::whatChanged(int side) {
  SideWidgets& w = m_sides[static_cast<std::size_t>(side)];
  if (kindOf(w.what->currentData()) != Kind::kModelFile) return;
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Compare with model"), w.file, tr("Intention models (*.json)"));
  if (!file.isEmpty()) {
    w.file = file;
    w.what->setItemText(w.what->currentIndex(), tr("Model file: %1").arg(QFileInfo(file).fileName()));
  }
}

CompareChoice CompareDialog::choice(int side) const {
  const SideWidgets& w = m_sides[static_cast<std::size_t>(side)];
  CompareChoice c;
  c.kind = kindOf(w.what->currentData());
  c.labelVersion = w.what->currentData().toStringList().value(1);
  c.modelFile = w.file;
  c.windowS = w.window->value();
  c.scoring = static_cast<intent::Scoring>(w.scoring->currentData().toInt());
  return c;
}

void CompareDialog::accept() {
  for (int s = 0; s < 2; ++s)
    if (choice(s).kind == Kind::kModelFile && choice(s).modelFile.isEmpty()) {
      QMessageBox::warning(this, tr("Compare"), tr("Choose the model file of side %1.").arg(s == 0 ? "A" : "B"));
      return;
    }
  QDialog::accept();
}

}  // namespace intentscope::widgets
