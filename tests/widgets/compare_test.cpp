// Analysis → Compare… (issue 20): two models with a known difference — the
// same likelihood-rule model with its decision threshold raised — compared on a study: the
// changed samples are exactly the predictions whose score the raise left
// below the threshold, the panel lists them by trial, a double-click replays
// one, and the dialog offers the previous and the current model after a load.
// The Compare tab's figures export as valid SVG with their axis titles.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <utility>

#include <unistd.h>

#include <QLabel>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTest>
#include <QTreeWidget>
#include <QXmlStreamReader>
#include <gtest/gtest.h>

#include "engine/eval/comparison.h"
#include "engine/eval/dataset.h"
#include "engine/intent/intention_model.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/analysis/analysis_panel.h"
#include "widgets/analysis/compare_dialog.h"
#include "widgets/analysis/compare_panel.h"
#include "widgets/analysis/compare_runner.h"
#include "widgets/export/figure_export.h"
#include "widgets/mainwindow/analysis_controller.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/mainwindow/model_controller.h"
#include "widgets/playback/playback_clock.h"
#include "widgets/replay/replay_session.h"

namespace intentscope::widgets {
namespace {

TEST(CompareTest, ARaisedThresholdChangesExactlyThePredictionsItNoLongerClears) {
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  MainWindow window(options);
  window.resize(1600, 1000);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(sim.directory.string())));
  ASSERT_TRUE(window.loadModel(QString::fromStdString(sim.modelFile.string())));

  // The likelihood rule decides by the model's threshold (the ratio rule by 0).
  auto a = std::make_shared<const intent::IntentionModel>(intent::WithoutBackground(sim.model));
  auto data = eval::BuildEvaluationData(sim.loaded.study, window.session()->labels());
  ASSERT_TRUE(data);
  const eval::ComparisonSide sideA = eval::SideFromModel(*data, *a, "A");
  // B: the threshold raised to the median score of A's predictions; what to
  // expect, from A's own samples: the predictions scored at most that.
  std::vector<double> scores;
  for (const eval::SampleOutcome& s : sideA.samples)
    if (s.predicted >= 0) scores.push_back(s.score);
  ASSERT_FALSE(scores.empty());
  std::nth_element(scores.begin(), scores.begin() + static_cast<std::ptrdiff_t>(scores.size() / 2), scores.end());
  auto raised = std::make_shared<intent::IntentionModel>(*a);
  raised->threshold = scores[scores.size() / 2];
  int expectChanged = 0, expectBroken = 0;
  for (const eval::SampleOutcome& s : sideA.samples) {
    if (s.predicted < 0 || s.score > raised->threshold) continue;
    ++expectChanged;
    expectBroken += s.predicted == s.truth;
  }
  ASSERT_GT(expectChanged, 0) << "the raise must matter on this study";

  AnalysisController* analysis = window.analysis();
  QSignalSpy finished(analysis->compareRunner(), &CompareRunner::finished);
  CompareSide sa, sb;
  sa.model = a;
  sa.name = "threshold t";
  sb.model = raised;
  sb.name = "threshold raised";
  analysis->compare(sa, sb);
  ASSERT_TRUE(finished.wait(120000)) << window.lastError().toStdString();
  ComparePanel* panel = analysis->panel()->comparePanel();
  ASSERT_NE(panel->result(), nullptr);
  const eval::Comparison& c = panel->result()->comparison;
  EXPECT_EQ(static_cast<int>(c.changed.size()), expectChanged);
  EXPECT_EQ(c.broken, expectBroken);
  EXPECT_EQ(c.fixed, 0) << "a higher threshold never makes a prediction right";
  for (const eval::ChangedSample& s : c.changed) EXPECT_EQ(s.predicted_b, -1);
  EXPECT_EQ(analysis->panel()->tabs()->currentWidget(), panel) << "the Compare tab is shown";
  EXPECT_TRUE(panel->summary()->text().contains("threshold raised"));
  EXPECT_GT(panel->classTable()->rowCount(), 0);

  // The list holds every changed frame, grouped by trial; a double-click replays one.
  QTreeWidget* list = panel->changedList();
  panel->tabs()->setCurrentWidget(list);
  int frames = 0;
  for (int t = 0; t < list->topLevelItemCount(); ++t)
    for (int k = 0; k < list->topLevelItem(t)->childCount(); ++k)
      frames += list->topLevelItem(t)->child(k)->text(2).remove(QLocale().groupSeparator()).toInt();
  EXPECT_EQ(frames, expectChanged);
  QTreeWidgetItem* span = list->topLevelItem(0)->child(0);
  const QString trial = list->topLevelItem(0)->text(0);
  const double start = span->data(0, Qt::UserRole + 2).toDouble();
  list->scrollToItem(span);
  QTest::qWait(50);
  ASSERT_TRUE(list->viewport()->rect().contains(list->visualItemRect(span).center()))
      << "span at " << list->visualItemRect(span).y() << " of a " << list->viewport()->height() << " px list";
  QSignalSpy replayed(analysis, &AnalysisController::replayRequested);
  // A double click is a press, a release, then the double-click event.
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(span).center());
  QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(span).center());
  ASSERT_EQ(replayed.size(), 1);
  EXPECT_EQ(QString::fromStdString(window.session()->trial()->info.id), trial);
  EXPECT_NEAR(window.session()->clock()->time(), start, 1e-9);
  EXPECT_TRUE(window.session()->modelSource().contains("side B")) << window.session()->modelSource().toStdString();

  // A new model makes the comparison stale (its sides may be the current model).
  EXPECT_FALSE(panel->isStale());
  ASSERT_TRUE(window.loadModel(QString::fromStdString(sim.modelFile.string())));
  EXPECT_TRUE(panel->isStale());
  EXPECT_TRUE(panel->summary()->text().contains("Stale"));

  // Every comparison figure is listed for File → Export Figure….
  QStringList stems;
  for (const FigureSource& s : analysis->panel()->figureSources()) stems << s.stem;
  for (const char* stem : {"compare_f1", "compare_predictability", "compare_confusion_a", "compare_confusion_b"})
    EXPECT_TRUE(stems.contains(stem)) << stem;
}

/// The texts of an SVG's <text> elements, or nothing when it is not well-formed XML.
std::optional<QStringList> SvgTexts(const QByteArray& svg, QString* error) {
  QXmlStreamReader xml(svg);
  QStringList texts;
  while (!xml.atEnd())
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("text"))
      texts << xml.readElementText(QXmlStreamReader::IncludeChildElements);
  if (xml.hasError()) {
    *error = QStringLiteral("line %1: %2").arg(xml.lineNumber()).arg(xml.errorString());
    return std::nullopt;
  }
  return texts;
}

TEST(CompareTest, TheComparisonsFiguresExportAsValidSvgWithTheirAxisTitles) {
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  MainWindow window(options);
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(sim.directory.string())));
  auto a = std::make_shared<const intent::IntentionModel>(intent::WithoutBackground(sim.model));
  auto b = std::make_shared<intent::IntentionModel>(*a);
  b->threshold += 5;
  CompareSide sa, sb;
  sa.model = a;
  sa.name = "model A";
  sb.model = b;
  sb.name = "model B";
  AnalysisController* analysis = window.analysis();
  QSignalSpy finished(analysis->compareRunner(), &CompareRunner::finished);
  analysis->compare(sa, sb);
  ASSERT_TRUE(finished.wait(120000)) << window.lastError().toStdString();

  // Each figure's axis titles (and the confusion matrices' colour bar), as the report's figure code writes them.
  const std::map<QString, QStringList> titles = {
      {"compare_f1", {"class (target object)", "F1 [%]"}},
      {"compare_predictability", {"class (target object)", "predictability [%]"}},
      {"compare_confusion_a", {"true class", "predicted class", "share of the true class [%]"}},
      {"compare_confusion_b", {"true class", "predicted class", "share of the true class [%]"}},
  };
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("intentscope-compare-export-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  int exported = 0;
  for (const FigureSource& source : analysis->panel()->figureSources()) {
    const auto expected = titles.find(source.stem);
    if (expected == titles.end()) continue;
    ++exported;
    // At the default size and laid out again at another (one IEEE column, 60 mm high).
    ExportOptions resized;
    resized.widthMm = 88.9;
    resized.heightMm = 60;
    const ExportOptions atDefault{source.defaultMm.width(), source.defaultMm.height()};
    for (const auto& [o, suffix] : {std::pair{atDefault, "-default.svg"}, std::pair{resized, "-resized.svg"}}) {
      const QString file = QString::fromStdString((dir / (source.stem.toStdString() + suffix)).string());
      const auto error = ExportFigure(source, file, o);
      ASSERT_FALSE(error) << error->toStdString();
      std::ifstream in(file.toStdString(), std::ios::binary);
      const QByteArray svg = QByteArray::fromStdString(
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
      ASSERT_GT(svg.size(), 1000) << file.toStdString();
      QString xmlError;
      const auto texts = SvgTexts(svg, &xmlError);
      ASSERT_TRUE(texts) << file.toStdString() << ": not well-formed, " << xmlError.toStdString();
      QSvgRenderer renderer(svg);
      ASSERT_TRUE(renderer.isValid()) << file.toStdString();
      EXPECT_NEAR(renderer.viewBoxF().width(), o.widthMm / 25.4 * 72, 0.5) << "1 unit = 1 pt at the chosen width";
      for (const QString& title : expected->second)
        EXPECT_TRUE(texts->contains(title))
            << file.toStdString() << " lacks \"" << title.toStdString() << "\" in " << texts->join(" | ").toStdString();
      if (!source.stem.startsWith("compare_confusion")) {
        for (const char* side : {"A: model A", "B: model B"})
          EXPECT_TRUE(texts->contains(side)) << file.toStdString() << ": the legend names the sides";
      }
    }
  }
  EXPECT_EQ(exported, static_cast<int>(titles.size())) << "every comparison figure is offered";
  std::filesystem::remove_all(dir);
}

TEST(CompareTest, TheDialogOffersThePreviousAndTheCurrentModelAfterALoad) {
  MainWindow::Options options;
  options.restoreSession = false;
  options.errorDialogs = false;
  options.trainDemoModel = false;
  MainWindow window(options);
  const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
  ASSERT_TRUE(window.openStudyNow(QString::fromStdString(sim.directory.string())));
  ASSERT_TRUE(window.loadModel(QString::fromStdString(sim.modelFile.string())));
  EXPECT_FALSE(window.models()->previousModel().model);
  ASSERT_TRUE(window.loadModel(QString::fromStdString(sim.modelFile.string())));
  EXPECT_TRUE(window.models()->previousModel().model) << "a second load keeps the first as the previous";

  CompareDialog::Offer offer;
  offer.currentModel = "new.json";
  offer.previousModel = "old.json";
  offer.labelVersions = {"v1"};
  CompareDialog dialog(offer);
  EXPECT_EQ(dialog.choice(0).kind, CompareChoice::Kind::kPreviousModel);
  EXPECT_EQ(dialog.choice(1).kind, CompareChoice::Kind::kCurrentModel);
  ASSERT_TRUE(dialog.select(1, CompareChoice::Kind::kCrossValidation, "v1"));
  EXPECT_EQ(dialog.choice(1).labelVersion, "v1");
  CompareDialog noModels(CompareDialog::Offer{{}, {}, {"v1"}});
  EXPECT_EQ(noModels.choice(0).kind, CompareChoice::Kind::kCrossValidation);
  EXPECT_EQ(noModels.choice(0).labelVersion, "v1");
  EXPECT_EQ(noModels.choice(1).labelVersion, "") << "B: the labels as edited";
}

}  // namespace
}  // namespace intentscope::widgets
