// Figure export (issue 20 "Export"): a chart laid out again at a chosen size
// in mm, the timelines as the screen shows them, the 3D view's frame at a
// chosen resolution — PNG at the chosen dpi, SVG and PDF read back (valid,
// the axis titles present), the CSV of the drawn data beside — and the
// dialog that File → Export Figure… opens.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include <QFileInfo>
#include <QImage>
#include <QSettings>
#include <QSvgRenderer>
#include <QTest>
#include <gtest/gtest.h>

#include "engine/eval/chart.h"
#include "tests/widgets/gui_test_support.h"
#include "tests/widgets/simulated_study.h"
#include "widgets/export/figure_export.h"
#include "widgets/export/figure_export_dialog.h"
#include "widgets/mainwindow/figure_controller.h"
#include "widgets/mainwindow/main_window.h"
#include "widgets/replay/replay_session.h"
#include "widgets/timeline/timeline_panel.h"

namespace intentscope::widgets {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The text of a PDF (poppler's pdftotext, installed by packaging/install-deps.sh).
std::string PdfText(const fs::path& pdf) {
  const std::string command = "pdftotext -layout '" + pdf.string() + "' - 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  std::string text;
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr) text += buffer;
  return text;
}

/// The page size of a PDF in pt, from pdfinfo ("Page size: 340.16 x 226.77 pts").
QSizeF PdfPageSize(const fs::path& pdf) {
  const std::string command = "pdfinfo '" + pdf.string() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  char buffer[512];
  double w = 0, h = 0;
  while (pipe && std::fgets(buffer, sizeof buffer, pipe.get()) != nullptr)
    if (std::sscanf(buffer, "Page size: %lf x %lf pts", &w, &h) == 2) break;
  return {w, h};
}

class FigureExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intentscope-figure-export-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!getenv("KEEP_EXPORTS")) fs::remove_all(dir_);
  }
  QString file(const std::string& name) const { return QString::fromStdString((dir_ / name).string()); }
  fs::path dir_;
};

eval::NamedChart SampleChart() {
  eval::LineChart c;
  c.title = "F1 and predictability vs window size";
  c.x_label = "window Δt [s]";
  c.y_label = "F1, predictability [%]";
  c.x_max = 1.25;
  c.y_max = 100;
  c.series = {{"F1", {0.15, 0.45, 1.2}, {40, 62, 58}, "#0072b2"}};
  return {"window_size", c, eval::FigureStyle{}};
}

TEST_F(FigureExportTest, AChartIsLaidOutAgainAtTheChosenSize) {
  const FigureSource source = ChartSource(SampleChart(), "Window size");
  ExportOptions options;
  options.widthMm = 120;
  options.heightMm = 80;
  options.dpi = 600;
  options.csv = true;
  for (const char* suffix : {"svg", "png", "pdf"}) {
    const auto error = ExportFigure(source, file(std::string("chart.") + suffix), options);
    ASSERT_FALSE(error) << error->toStdString();
  }
  const std::string svg = Slurp(dir_ / "chart.svg");
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  ASSERT_TRUE(renderer.isValid());
  EXPECT_NEAR(renderer.viewBoxF().width(), 120 / 25.4 * 72, 0.5) << "1 unit = 1 pt at the chosen width";
  EXPECT_NEAR(renderer.viewBoxF().height(), 80 / 25.4 * 72, 0.5);
  EXPECT_NE(svg.find("window Δt [s]"), std::string::npos);
  const QImage png(file("chart.png"));
  EXPECT_EQ(png.width(), qRound(120 / 25.4 * 600));
  EXPECT_NEAR(png.dotsPerMeterX() * 0.0254, 600, 1) << "the PNG records its dpi";
  EXPECT_GT(testing::GreyVariance(png, png.rect()), 100.0) << "not blank";
  const std::string pdf = PdfText(dir_ / "chart.pdf");
  EXPECT_NE(pdf.find("window"), std::string::npos) << pdf;
  EXPECT_NE(pdf.find("predictability [%]"), std::string::npos) << pdf;
  EXPECT_NEAR(PdfPageSize(dir_ / "chart.pdf").width(), 120 / 25.4 * 72, 1);
  EXPECT_EQ(Slurp(dir_ / "chart.csv"), "series,x,y\nF1,0.15,40\nF1,0.45,62\nF1,1.2,58\n");
  EXPECT_TRUE(ExportFigure(source, file("chart.gif"), options)) << "an unknown format is an error";
  EXPECT_TRUE(ExportFigure(source, "/nonexistent-dir/x.svg", options)) << "an unwritable path is an error";
}

class WindowFigureTest : public FigureExportTest {
 protected:
  void SetUp() override {
    FigureExportTest::SetUp();
    MainWindow::Options options;
    options.restoreSession = false;
    options.errorDialogs = false;
    window_ = std::make_unique<MainWindow>(options);
    window_->resize(1400, 860);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    const testing::SimulatedStudy& sim = testing::TinySimulatedStudy();
    ASSERT_TRUE(window_->openStudyNow(QString::fromStdString(sim.directory.string())));
    ASSERT_TRUE(window_->selectTrial("P01-right-01"));
    ASSERT_TRUE(window_->loadModel(QString::fromStdString(sim.modelFile.string())));
    ASSERT_TRUE(testing::WaitForAnalysis(*window_->session()));
    QTest::qWait(50);
  }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(WindowFigureTest, TheTimelinesExportAsTheScreenShowsThem) {
  const FigureSource source = window_->figures()->timelineSource();
  const QSize before = window_->timelines()->size();
  ExportOptions options;
  options.widthMm = 181.9;
  options.csv = true;
  for (const char* suffix : {"svg", "png", "pdf"}) {
    const auto error = ExportFigure(source, file(std::string("timelines.") + suffix), options);
    ASSERT_FALSE(error) << error->toStdString();
  }
  EXPECT_EQ(window_->timelines()->size(), before) << "the window keeps its layout";
  const std::string svg = Slurp(dir_ / "timelines.svg");
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  ASSERT_TRUE(renderer.isValid());
  EXPECT_NE(svg.find("time [s]"), std::string::npos) << "the axis titles are text";
  const QImage png(file("timelines.png"));
  EXPECT_EQ(png.width(), qRound(181.9 / 25.4 * 300));
  EXPECT_NEAR(double(png.height()) / png.width(), double(before.height()) / before.width(), 0.01)
      << "the on-screen aspect ratio";
  EXPECT_GT(testing::GreyVariance(png, png.rect()), 100.0) << "not blank";
  const std::string pdf = PdfText(dir_ / "timelines.pdf");
  EXPECT_NE(pdf.find("time [s]"), std::string::npos) << pdf.substr(0, 400);
  EXPECT_NE(pdf.find("Score per candidate"), std::string::npos);
  EXPECT_NEAR(PdfPageSize(dir_ / "timelines.pdf").width(), 181.9 / 25.4 * 72, 1);
  const std::string csv = Slurp(dir_ / "timelines.csv");
  EXPECT_EQ(csv.rfind("plot,series,x,y\n", 0), 0u);
  EXPECT_NE(csv.find("Score per candidate"), std::string::npos);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

TEST_F(WindowFigureTest, TheSceneExportsItsFrameAtTheChosenResolution) {
  const FigureSource source = window_->figures()->sceneSource();
  EXPECT_FALSE(source.vector);
  ExportOptions options;
  options.widthMm = 2000 / 300.0 * 25.4;  // 2000 px at 300 dpi
  const auto error = ExportFigure(source, file("scene.png"), options);
  ASSERT_FALSE(error) << error->toStdString();
  const QImage png(file("scene.png"));
  EXPECT_EQ(png.width(), 2000);
  EXPECT_GT(testing::GreyVariance(png, png.rect()), 100.0) << "not blank";
  EXPECT_TRUE(ExportFigure(source, file("scene.svg"), options)) << "the 3D view is a raster";
}

TEST_F(WindowFigureTest, ExportFigureListsEveryFigureAndRemembersTheChoices) {
  int current = -1;
  const QList<FigureSource> sources = window_->figures()->sources(&current);
  ASSERT_GE(sources.size(), 2);  // no evaluation yet: the timelines and the 3D view
  EXPECT_EQ(current, 0);
  FigureExportDialog dialog(sources, 0, window_.get());
  dialog.setFile(file("fig.png"));
  ExportOptions options;
  options.widthMm = 88.9;
  options.dpi = 150;
  options.csv = true;
  dialog.setOptions(options);
  const auto error = dialog.exportNow();
  ASSERT_FALSE(error) << error->toStdString();
  EXPECT_EQ(dialog.written(), (QStringList{file("fig.png"), file("fig.csv")}));
  EXPECT_EQ(QImage(file("fig.png")).width(), qRound(88.9 / 25.4 * 150));
  FigureExportDialog again(sources, 0, window_.get());
  EXPECT_EQ(again.options().dpi, 150) << "the dpi persists";
  EXPECT_NEAR(again.options().widthMm, 88.9, 0.05) << "and the figure's size";
  EXPECT_EQ(QFileInfo(again.file()).absolutePath(), QString::fromStdString(dir_.string())) << "and the folder";
}

}  // namespace
}  // namespace intentscope::widgets
