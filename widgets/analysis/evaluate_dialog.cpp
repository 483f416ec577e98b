#include "widgets/analysis/evaluate_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVariantMap>
#include <QVBoxLayout>

namespace intentscope::widgets {
namespace {

QString fromView(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<int>(s.size())); }

}  // namespace

EvaluateDialog::EvaluateDialog(QWidget* parent) : QDialog(parent) {
  setObjectName("evaluateDialog");
  setWindowTitle(tr("Evaluate Study"));
  const eval::EvaluationOptions defaults;
  auto* form = new QFormLayout;
  auto* sets = new QHBoxLayout;
  for (intent::FeatureSet set : intent::kAllFeatureSets) {
    auto* box = new QCheckBox(fromView(intent::ToString(set)), this);
    box->setObjectName(QStringLiteral("featureSet-%1").arg(fromView(intent::ToString(set))));
    box->setChecked(true);
    box->setProperty("set", static_cast<int>(set));
    if (set == intent::FeatureSet::kAll) {
      box->setEnabled(false);  // the main run
      box->setToolTip(
          tr("Always evaluated: the confusion matrix, per-class scores, window sweep, earliness and "
             "hand-over come from all features with users folds"));
    }
    sets->addWidget(box);
    m_sets.append(box);
  }
  form->addRow(tr("Feature sets:"), sets);
  m_validation = new QComboBox(this);
  m_validation->setObjectName("validationBox");
  m_validation->addItem(tr("users and hands"), QStringLiteral("both"));
  m_validation->addItem(tr("users (%1 folds across participants)").arg(defaults.user_folds), QStringLiteral("users"));
  m_validation->addItem(tr("hands (train on one, test on the other)"), QStringLiteral("hands"));
  form->addRow(tr("Validation:"), m_validation);
  m_window = new QDoubleSpinBox(this);
  m_window->setObjectName("windowBox");
  m_window->setRange(0.05, 2.0);
  m_window->setSingleStep(0.05);
  m_window->setDecimals(2);
  m_window->setSuffix(tr(" s"));
  m_window->setValue(defaults.training.window_s);
  form->addRow(tr("Window Δt:"), m_window);
  m_threshold = new QDoubleSpinBox(this);
  m_threshold->setObjectName("thresholdBox");
  m_threshold->setRange(-1000, 1000);
  m_threshold->setDecimals(1);
  m_threshold->setValue(defaults.training.threshold);
  form->addRow(tr("Log-likelihood threshold:"), m_threshold);
  m_scoring = new QComboBox(this);
  m_scoring->setObjectName("scoringBox");
  for (intent::Scoring s : {intent::Scoring::kLikelihoodRatio, intent::Scoring::kLikelihood})
    m_scoring->addItem(fromView(intent::ToString(s)), fromView(intent::ToString(s)));
  m_scoring->setCurrentIndex(m_scoring->findData(fromView(intent::ToString(defaults.training.scoring))));
  m_scoring->setToolTip(tr("The rule the results lead with; the ablation shows both"));
  form->addRow(tr("Scoring rule:"), m_scoring);
  m_aoi = new QComboBox(this);
  m_aoi->setObjectName("aoiBox");
  for (gaze::AoiShapes s : {gaze::AoiShapes::kBoundingBoxes, gaze::AoiShapes::kExact})
    m_aoi->addItem(fromView(gaze::ToString(s)), fromView(gaze::ToString(s)));
  m_aoi->setCurrentIndex(
      m_aoi->findData(fromView(gaze::ToString(features::StudyFeaturesOptions{}.features.aoi.shapes))));
  form->addRow(tr("AOI geometry:"), m_aoi);
  m_sweep = new QCheckBox(tr("Window-size sweep (0.15–1.2 s)"), this);
  m_sweep->setObjectName("sweepBox");
  m_sweep->setChecked(true);
  form->addRow(QString(), m_sweep);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Evaluate"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Runs what intentscope-cli evaluate runs, on the labels as edited."), this));
  layout->addWidget(buttons);
}

EvaluationSettings EvaluateDialog::settings() const {
  EvaluationSettings s;
  eval::EvaluationOptions& e = s.evaluation;
  e.feature_sets.clear();
  for (QCheckBox* box : m_sets)
    if (box->isChecked()) e.feature_sets.push_back(static_cast<intent::FeatureSet>(box->property("set").toInt()));
  const QString validation = m_validation->currentData().toString();
  e.users_validation = validation != QLatin1String("hands");
  e.hands_validation = validation != QLatin1String("users");
  e.training.window_s = m_window->value();
  e.training.threshold = m_threshold->value();
  e.training.scoring = *intent::ParseScoring(m_scoring->currentData().toString().toStdString());
  if (!m_sweep->isChecked()) e.window_sweep_s.clear();
  s.features.features.aoi.shapes = *gaze::ParseAoiShapes(m_aoi->currentData().toString().toStdString());
  return s;
}

QVariantMap EvaluateDialog::toMap() const {
  QVariantMap map;
  QStringList sets;
  for (QCheckBox* box : m_sets)
    if (box->isChecked()) sets << box->text();
  map[QStringLiteral("sets")] = sets;
  map[QStringLiteral("validation")] = m_validation->currentData();
  map[QStringLiteral("window")] = m_window->value();
  map[QStringLiteral("threshold")] = m_threshold->value();
  map[QStringLiteral("scoring")] = m_scoring->currentData();
  map[QStringLiteral("aoi")] = m_aoi->currentData();
  map[QStringLiteral("sweep")] = m_sweep->isChecked();
  return map;
}

void EvaluateDialog::fromMap(const QVariantMap& map) {
  if (map.isEmpty()) return;
  const QStringList sets = map.value(QStringLiteral("sets")).toStringList();
  for (QCheckBox* box : m_sets) box->setChecked(!box->isEnabled() || sets.contains(box->text()));
  const auto choose = [&](QComboBox* box, const char* key) {
    const int index = box->findData(map.value(QLatin1String(key)));
    if (index >= 0) box->setCurrentIndex(index);
  };
  choose(m_validation, "validation");
  choose(m_scoring, "scoring");
  choose(m_aoi, "aoi");
  m_window->setValue(map.value(QStringLiteral("window"), m_window->value()).toDouble());
  m_threshold->setValue(map.value(QStringLiteral("threshold"), m_threshold->value()).toDouble());
  m_sweep->setChecked(map.value(QStringLiteral("sweep"), true).toBool());
}

}  // namespace intentscope::widgets
