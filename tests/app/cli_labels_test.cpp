// End-to-end: intentscope-cli labels check / diff / export / import on a small
// simulated study.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/study/label_rules.h"
#include "engine/study/label_versions.h"
#include "tests/support/run_command.h"

namespace intentscope {
namespace {

using ::testing::HasSubstr;
using testing::RunCommand;

const std::string kCli = INTENTSCOPE_CLI;

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> Fields(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

std::string Row(const std::vector<std::string>& f) {
  return f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5];
}

class CliLabelsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("intentscope-cli-labels-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const auto r = RunCommand(kCli + " simulate --out " + Study() + " --participants 2 --trials-per-block 2 --seed 3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    labels_ = Lines(Slurp(std::filesystem::path(Study()) / "labels.csv"));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string Study() { return (dir_ / "study").string(); }
  static std::string Write(const std::string& name, const std::vector<std::string>& lines) {
    const auto path = dir_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << Join(lines);
    return path.string();
  }
  static std::filesystem::path dir_;
  static std::vector<std::string> labels_;  // the study's labels.csv, header first
};

std::filesystem::path CliLabelsTest::dir_;
std::vector<std::string> CliLabelsTest::labels_;

TEST_F(CliLabelsTest, TheSimulatedStudysLabelsPass) {
  ASSERT_EQ(labels_.size(), 1u + 2 * 4 * 2 * 2);
  const auto r = RunCommand(kCli + " labels check " + Study());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output,
            (std::filesystem::path(Study()) / "labels.csv").string() + ": 32 segments in 16 trials, every rule kept\n");
}

TEST_F(CliLabelsTest, EveryViolationIsPrintedWithFileLineTrialHandAndRule) {
  std::vector<std::string> lines = labels_;
  auto f2 = Fields(lines[1]);  // a pick of the right hand: start 0
  auto f3 = Fields(lines[2]);  // its place
  ASSERT_EQ(f2[2], "pick");
  ASSERT_EQ(f3[2], "place");
  const std::string trial = f2[0], hand = f2[1];
  std::swap(f2[3], f2[4]);  // end before start
  lines[1] = Row(f2);
  f3[5] = "a0";  // a place onto a cylinder
  lines[2] = Row(f3);
  lines.push_back(trial + "," + hand + ",pick," + f3[3] + "," + f3[4] +
                  ",nothing");                                 // line 34: unknown target, overlaps line 3
  lines.push_back("P09-right-00," + hand + ",pick,0,0.5,a0");  // line 35: unknown trial
  const std::string bad = Write("bad.csv", lines);
  const auto r = RunCommand(kCli + " labels check " + Study() + " --labels " + bad);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto out = Lines(r.output);
  ASSERT_EQ(out.size(), 6u) << r.output;
  EXPECT_THAT(out[0], ::testing::StartsWith(bad + ":2: " + trial + " " + hand +
                                            ": start before end: end 0 is not after start"));
  EXPECT_EQ(
      out[1].rfind(bad + ":3: " + trial + " " + hand + ": target fits phase: 'a0' cannot be the target of a place", 0),
      0u)
      << out[1];
  EXPECT_EQ(out[2], bad + ":34: " + trial + " " + hand + ": target exists: no object 'nothing' in the scene");
  EXPECT_THAT(out[3],
              ::testing::StartsWith(bad + ":34: " + trial + " " + hand + ": no overlap: overlaps the place a0"));
  EXPECT_THAT(out[3], ::testing::EndsWith("(line 3)"));
  EXPECT_EQ(out[4], bad + ":35: P09-right-00 " + hand + ": trial exists: no trial 'P09-right-00' in the study");
  EXPECT_EQ(out[5], bad + ": 5 violations in 4 of 34 segments");
}

TEST_F(CliLabelsTest, ABrokenLabelsFileInTheStudyIsCheckedNotRefused) {
  const auto copy = dir_ / "copy";
  std::filesystem::copy(Study(), copy, std::filesystem::copy_options::recursive);
  std::vector<std::string> lines = labels_;
  auto f = Fields(lines[1]);
  f[4] = "99";
  lines[1] = Row(f);
  std::ofstream(copy / "labels.csv") << Join(lines);
  const auto r = RunCommand(kCli + " labels check " + copy.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr((copy / "labels.csv").string() + ":2: " + f[0] + " " + f[1] +
                                  ": inside trial: end 99 is after the trial's last frame"));
  // The pick now also covers its place, which starts later: the place breaks "no overlap".
  EXPECT_THAT(r.output, HasSubstr((copy / "labels.csv").string() + ":3: " + f[0] + " " + f[1] +
                                  ": no overlap: overlaps the pick " + f[5] + " [0, 99] (line 2)\n"));
  EXPECT_THAT(r.output, HasSubstr(": 2 violations in 2 of 32 segments\n"));
  EXPECT_EQ(std::vector<std::string>(Lines(Slurp(copy / "labels.csv"))), lines) << "check never writes";
  std::filesystem::remove_all(copy);
}

TEST_F(CliLabelsTest, CheckReadsAVersionByName) {
  const std::string v = Write("study/labels/v1.csv", labels_);
  auto r = RunCommand(kCli + " labels check " + Study() + " --version v1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, v + ": 32 segments in 16 trials, every rule kept\n");
  r = RunCommand(kCli + " labels check " + Study() + " --version nope");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("no label version 'nope'"));
  std::filesystem::remove_all(dir_ / "study" / "labels");
}

// Issue 22: labels.csv and a version's CSV that are symlinks out of the study
// are refused by name, unread (nothing of the file elsewhere is quoted).
TEST_F(CliLabelsTest, LabelFilesThatLeadOutOfTheStudyAreRefusedUnread) {
  const std::string outside = Write("outside.csv", {"root:x:0:0:secret line"});
  const std::filesystem::path labels = dir_ / "study" / "labels.csv";
  std::filesystem::create_directories(dir_ / "study" / "labels");
  std::filesystem::create_symlink(outside, dir_ / "study" / "labels" / "evil.csv");
  for (const std::string& args : {std::string(" --version evil"), std::string()}) {
    if (args.empty()) {
      std::filesystem::remove(labels);
      std::filesystem::create_symlink(outside, labels);
    }
    const auto r = RunCommand(kCli + " labels check " + Study() + args);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("lies outside the study folder")) << args;
    EXPECT_THAT(r.output, ::testing::Not(HasSubstr("secret"))) << args;
  }
  std::filesystem::remove_all(dir_ / "study" / "labels");
  std::filesystem::remove(labels);
  Write("study/labels.csv", labels_);  // the study as the other tests expect it
}

TEST_F(CliLabelsTest, ASyntaxErrorNamesFileLineAndColumn) {
  std::vector<std::string> lines = labels_;
  auto f = Fields(lines[3]);
  f[3] = "soon";
  lines[3] = Row(f);
  const std::string bad = Write("syntax.csv", lines);
  const auto r = RunCommand(kCli + " labels check " + Study() + " --labels " + bad);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr(bad));
  EXPECT_THAT(r.output, HasSubstr("4"));
  EXPECT_THAT(r.output, HasSubstr("soon"));
}

TEST_F(CliLabelsTest, DiffPrintsAddedRemovedRetargetedAndMovedWithTheShiftInFrames) {
  std::vector<std::string> b = labels_;
  // Line 2 (a pick): end 3 frames later at 120 Hz; line 5 (the next trial's pick): another cylinder.
  auto moved = Fields(b[1]);
  auto place = Fields(b[2]);
  place[3] = std::to_string(std::stod(place[3]) + 0.025);  // keep the place after the moved pick
  b[2] = Row(place);
  moved[4] = std::to_string(std::stod(moved[4]) + 0.025);
  b[1] = Row(moved);
  auto retarget = Fields(b[3]);
  ASSERT_EQ(retarget[2], "pick");
  const std::string old_target = retarget[5];
  retarget[5] = old_target == "a0" ? "a1" : "a0";
  b[3] = Row(retarget);
  const auto removed = Fields(b[6]);
  b.erase(b.begin() + 6);                                                                        // removed: A line 7
  b.push_back(removed[0] + "," + (removed[1] == "left" ? "right" : "left") + ",pick,0,0.1,a2");  // added
  const std::string a_file = (std::filesystem::path(Study()) / "labels.csv").string();
  const std::string b_file = Write("after.csv", b);

  const auto r = RunCommand(kCli + " labels diff " + Study() + " " + a_file + " " + b_file);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto out = Lines(r.output);
  ASSERT_EQ(out.size(), 6u) << r.output;
  EXPECT_EQ(out[0], "moved " + moved[0] + " " + moved[1] + " pick " + moved[5] +
                        ": start 0 frames, end +3 frames (A line 2, B line 2)");
  EXPECT_EQ(out[1], "moved " + place[0] + " " + place[1] + " place " + place[5] +
                        ": start +3 frames, end 0 frames (A line 3, B line 3)");
  EXPECT_EQ(out[2], "retargeted " + retarget[0] + " " + retarget[1] + " pick " + old_target + " -> " + retarget[5] +
                        ": start 0 frames, end 0 frames (A line 4, B line 4)");
  EXPECT_THAT(out[3], ::testing::StartsWith("removed " + removed[0] + " " + removed[1] + " " + removed[2] + " " +
                                            removed[5] + " ["));
  EXPECT_THAT(out[3], ::testing::EndsWith("(A line 7)"));
  EXPECT_EQ(out[4],
            "added " + removed[0] + " " + (removed[1] == "left" ? "right" : "left") + " pick a2 [0, 0.1] (B line 33)");
  EXPECT_EQ(out[5], "1 added, 1 removed, 1 retargeted, 2 moved, 28 unchanged");
}

TEST_F(CliLabelsTest, DiffOfALabelSetWithItselfIsEmptyAndTakesVersionNames) {
  Write("study/labels/v1.csv", labels_);
  const auto r =
      RunCommand(kCli + " labels diff " + Study() + " v1 " + (std::filesystem::path(Study()) / "labels.csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "0 added, 0 removed, 0 retargeted, 0 moved, 32 unchanged\n");
  // The study's labels.csv by its name, from any working directory.
  const auto named = RunCommand("cd / && " + kCli + " labels diff " + Study() + " labels.csv v1");
  EXPECT_EQ(named.exit_code, 0) << named.output;
  EXPECT_EQ(named.output, "0 added, 0 removed, 0 retargeted, 0 moved, 32 unchanged\n");
  std::filesystem::remove_all(dir_ / "study" / "labels");
}

// `labels versions`: the manifest's versions (saved through the engine, as the
// desktop tool saves them), then a CSV dropped into labels/ by hand.
TEST_F(CliLabelsTest, VersionsListsSavedAndHandMadeVersions) {
  const std::filesystem::path study = Study();
  auto r = RunCommand(kCli + " labels versions " + Study());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "no label versions in " + (study / "labels").string() + "\n");

  const study::Labels labels = study::ReadLabelsUnchecked(study / "labels.csv").labels;
  const study::LabelVersion v1 = study::SaveLabelVersion(study, "v1", labels, "labels.csv");
  const study::LabelVersion fewer =
      study::SaveLabelVersion(study, "fewer", study::Labels(labels.begin(), labels.begin() + 4), "v1");
  Write("study/labels/by-hand.csv", labels_);
  r = RunCommand(kCli + " labels versions " + Study());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto out = Lines(r.output);
  ASSERT_EQ(out.size(), 4u) << r.output;
  EXPECT_EQ(out[0], "name     created               based on    segments  sha256");
  EXPECT_EQ(out[1], "v1       " + v1.created + "  labels.csv        32  " + v1.sha256.substr(0, 12));
  EXPECT_EQ(out[2], "fewer    " + fewer.created + "  v1                 4  " + fewer.sha256.substr(0, 12));
  EXPECT_THAT(out[3], ::testing::StartsWith("by-hand  -                     -                 32  "));
  EXPECT_THAT(out[3], ::testing::EndsWith("  (not in the manifest)"));

  // check and diff read versions by name through the same paths.
  r = RunCommand(kCli + " labels diff " + Study() + " v1 fewer");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 added, 28 removed, 0 retargeted, 0 moved, 4 unchanged"));
  r = RunCommand(kCli + " labels check " + Study() + " --version ../study/labels/v1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("has '/'"));
  std::filesystem::remove_all(study / "labels");
}

TEST_F(CliLabelsTest, LabelsNeedsASubcommand) {
  const auto r = RunCommand(kCli + " labels");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("subcommand is required"));
}

// ELAN round trip through the CLI: a study exported (one file per trial),
// one annotation retargeted as a researcher would in ELAN, imported back:
// exactly that one change, the recordings and labels.csv untouched.
TEST_F(CliLabelsTest, ExportToElanEditAndImportBackChangesExactlyWhatWasEdited) {
  const auto eaf = dir_ / "eaf";
  const std::string before = Slurp(std::filesystem::path(Study()) / "labels.csv");
  auto r = RunCommand(kCli + " labels export " + Study() + " --format eaf --out " + eaf.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(eaf)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 16u) << "2 participants × 4 blocks × 2 trials";

  // Retarget the first pick of the first trial file.
  std::string text = Slurp(files[0]);
  const std::size_t at = text.find("<ANNOTATION_VALUE>pick a");
  ASSERT_NE(at, std::string::npos);
  const std::size_t digit = at + std::string("<ANNOTATION_VALUE>pick a").size();
  const char old_target = text[digit];
  text[digit] = old_target == '0' ? '1' : '0';
  std::ofstream(files[0], std::ios::binary) << text;

  std::string all;
  for (const auto& f : files) all += " " + f;
  const auto out = dir_ / "imported.csv";
  r = RunCommand(kCli + " labels import " + Study() + all + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("from 16 ELAN files"));
  r = RunCommand(kCli + " labels diff " + Study() + " " + (std::filesystem::path(Study()) / "labels.csv").string() +
                 " " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 added, 0 removed, 1 retargeted, 0 moved,"));
  EXPECT_THAT(r.output, HasSubstr(std::string(" a") + old_target + " -> a"));
  EXPECT_EQ(Slurp(std::filesystem::path(Study()) / "labels.csv"), before) << "the study's labels are not rewritten";

  // One trial into one file, read back with the trial named.
  const auto one = dir_ / "one.eaf";
  r = RunCommand(kCli + " labels export " + Study() + " --trial P01-right-00 --out " + one.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCommand(kCli + " labels import " + Study() + " " + one.string() + " --trial P01-right-00 --out " +
                 (dir_ / "one.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = RunCommand(kCli + " labels diff " + Study() + " " + (std::filesystem::path(Study()) / "labels.csv").string() +
                 " " + (dir_ / "one.csv").string());
  EXPECT_THAT(r.output, HasSubstr("0 added, 0 removed, 0 retargeted, 0 moved,"));
}

}  // namespace
}  // namespace intentscope
