#include "engine/study/label_versions.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/common/input_error.h"
#include "engine/common/sha256.h"
#include "engine/scene/scene_json.h"
#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"

namespace intentscope::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

// One participant, one right-hand block, trials T1 and T2 of 10 frames at 10 Hz.
Study SmallStudy() {
  Study s;
  s.name = "small";
  s.scene = scene::LoadScene(intentscope::testing::ResourceDir() / "scenes" / "pick-place-12.json");
  s.frame_rate = 10.0;
  Participant p;
  p.id = "P01";
  Block b;
  for (const char* id : {"T1", "T2"}) {
    Trial t;
    t.info = {id, "P01", BlockType::kRight, 0, "a0", "b0", "red"};
    for (int i = 0; i < 10; ++i) t.time.push_back(0.1 * i);
    t.gaze.resize(10);
    t.head.resize(10);
    t.hands[0].resize(10);
    t.hands[1].resize(10);
    b.trials.push_back(std::move(t));
  }
  p.blocks.push_back(std::move(b));
  s.participants.push_back(std::move(p));
  return s;
}

Labels SomeLabels() {
  return {{"T1", Hand::kRight, Phase::kPick, 0.0, 0.4, "a0"},
          {"T1", Hand::kRight, Phase::kPlace, 0.4, 0.9, "b3"},
          {"T2", Hand::kRight, Phase::kPick, 0.0, 0.5, "a1"}};
}

bool Same(const Labels& a, const Labels& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].trial != b[i].trial || a[i].hand != b[i].hand || a[i].phase != b[i].phase || a[i].start != b[i].start ||
        a[i].end != b[i].end || a[i].target != b[i].target)
      return false;
  return true;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class LabelVersionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("intentscope-label-versions-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Manifest() const { return dir_ / "labels" / "manifest.json"; }
  void WriteManifest(const std::string& text) const {
    fs::create_directories(dir_ / "labels");
    std::ofstream(Manifest()) << text;
  }
  fs::path dir_;
};

TEST_F(LabelVersionsTest, NoLabelsFolderMeansNoVersions) { EXPECT_TRUE(ListLabelVersions(dir_).empty()); }

TEST_F(LabelVersionsTest, SaveListLoadRoundTrip) {
  const LabelVersion saved = SaveLabelVersion(dir_, "relabel-1", SomeLabels(), "labels.csv");
  const fs::path csv = dir_ / "labels" / "relabel-1.csv";
  EXPECT_EQ(LabelVersionPath(dir_, "relabel-1"), csv);
  EXPECT_EQ(saved.file, "labels/relabel-1.csv");
  EXPECT_THAT(saved.created, MatchesRegex("[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z"));
  EXPECT_EQ(saved.sha256, Sha256OfFile(csv));

  const auto versions = ListLabelVersions(dir_);
  ASSERT_EQ(versions.size(), 1u);
  const LabelVersion& v = versions[0];
  EXPECT_EQ(v.name, "relabel-1");
  EXPECT_EQ(v.file, "labels/relabel-1.csv");
  EXPECT_EQ(v.created, saved.created);
  EXPECT_EQ(v.based_on, "labels.csv");
  EXPECT_EQ(v.segments, 3u);
  EXPECT_EQ(v.sha256, saved.sha256);
  EXPECT_TRUE(v.listed);
  EXPECT_TRUE(Same(LoadLabelVersion(dir_, "relabel-1", SmallStudy()), SomeLabels()));

  // The manifest as docs/FORMAT.md describes it.
  const nlohmann::json j = nlohmann::json::parse(Slurp(Manifest()));
  EXPECT_EQ(j["schema"], 1);
  ASSERT_EQ(j["versions"].size(), 1u);
  EXPECT_EQ(j["versions"][0]["name"], "relabel-1");
  EXPECT_EQ(j["versions"][0]["file"], "labels/relabel-1.csv");
  EXPECT_EQ(j["versions"][0]["based_on"], "labels.csv");
  EXPECT_EQ(j["versions"][0]["segments"], 3);
  EXPECT_EQ(j["versions"][0]["sha256"], saved.sha256);
}

TEST_F(LabelVersionsTest, SavingAnExistingNameReplacesItsEntryInPlace) {
  SaveLabelVersion(dir_, "a", SomeLabels(), "");
  SaveLabelVersion(dir_, "b", SomeLabels(), "a");
  Labels fewer = SomeLabels();
  fewer.pop_back();
  const LabelVersion again = SaveLabelVersion(dir_, "a", fewer, "b");
  const auto versions = ListLabelVersions(dir_);
  ASSERT_EQ(versions.size(), 2u);
  EXPECT_EQ(versions[0].name, "a");
  EXPECT_EQ(versions[0].segments, 2u);
  EXPECT_EQ(versions[0].based_on, "b");
  EXPECT_EQ(versions[0].sha256, again.sha256);
  EXPECT_EQ(versions[1].name, "b");
  EXPECT_TRUE(Same(LoadLabelVersion(dir_, "a", SmallStudy()), fewer));
}

TEST_F(LabelVersionsTest, BadNamesAreRefusedAndNothingIsWritten) {
  for (const std::string& name : std::vector<std::string>{"", ".hidden", "a/b", "../up", "a b", "manifest", "default",
                                                          "é", std::string(65, 'x')}) {
    EXPECT_TRUE(LabelVersionNameProblem(name).has_value()) << name;
    EXPECT_THROW(SaveLabelVersion(dir_, name, SomeLabels(), ""), std::invalid_argument) << name;
    EXPECT_THROW(LabelVersionPath(dir_, name), std::invalid_argument) << name;
  }
  EXPECT_FALSE(fs::exists(dir_ / "labels"));
  EXPECT_THAT(*LabelVersionNameProblem("a/b"), HasSubstr("'/'"));
  EXPECT_THAT(*LabelVersionNameProblem("manifest"), HasSubstr("reserved"));
  for (const std::string& name : std::vector<std::string>{"v1", "Relabel_2.final", "a-b", std::string(64, 'x')})
    EXPECT_FALSE(LabelVersionNameProblem(name).has_value()) << name;
}

TEST_F(LabelVersionsTest, CsvFilesWithoutAManifestEntryAreListedToo) {
  SaveLabelVersion(dir_, "saved", SomeLabels(), "");
  SaveLabels(SomeLabels(), dir_ / "labels" / "zeta.csv");
  SaveLabels(SomeLabels(), dir_ / "labels" / "alpha.csv");
  std::ofstream(dir_ / "labels" / "broken.csv") << "trial,hand\nT1,right\n";
  std::ofstream(dir_ / "labels" / ".hidden.csv") << "not a version\n";
  std::ofstream(dir_ / "labels" / "notes.txt") << "not a version\n";
  const auto versions = ListLabelVersions(dir_);
  ASSERT_EQ(versions.size(), 4u);
  EXPECT_EQ(versions[0].name, "saved");
  EXPECT_EQ(versions[1].name, "alpha");
  EXPECT_EQ(versions[2].name, "broken");
  EXPECT_EQ(versions[3].name, "zeta");
  EXPECT_FALSE(versions[1].listed);
  EXPECT_EQ(versions[1].created, "");
  EXPECT_EQ(versions[1].based_on, "");
  EXPECT_EQ(versions[1].segments, 3u);
  EXPECT_EQ(versions[1].sha256, Sha256OfFile(dir_ / "labels" / "alpha.csv"));
  EXPECT_FALSE(versions[2].segments.has_value()) << "unparsable: listed, count unknown";

  // Without any manifest at all, the hand-made ones still show.
  fs::remove(Manifest());
  EXPECT_EQ(ListLabelVersions(dir_).size(), 4u);
  // Saving another version lists only that one in the new manifest; the rest stay unlisted.
  SaveLabelVersion(dir_, "zeta", SomeLabels(), "alpha");
  const auto after = ListLabelVersions(dir_);
  ASSERT_EQ(after.size(), 4u);
  EXPECT_EQ(after[0].name, "zeta");
  EXPECT_TRUE(after[0].listed);
}

// Loads a manifest `text` and returns the InputError it must cause.
InputError ManifestError(const fs::path& dir) {
  try {
    ListLabelVersions(dir);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted a bad manifest";
  return InputError("", 0, 0, "", "");
}

TEST_F(LabelVersionsTest, ManifestErrorsNameFileLineAndField) {
  const std::string sha(64, 'a');
  const std::string file = Manifest().string();
  struct Case {
    std::string text, field, words;
    std::size_t line;
  };
  const Case cases[] = {
      {"{\"schema\": 1,\n \"versions\": [\n", "versions[0]", "invalid JSON", 3},  // where the parser stopped
      {"{\"schema\": 2, \"versions\": []}", "schema", "unknown schema 2", 1},
      {"{\"schema\": 1}", "versions", "missing field 'versions'", 1},
      {"{\"schema\": 1,\n \"versions\": [\n  {\"name\": \"v1\", \"file\": \"labels/v1.csv\", \"created\": \"\",\n"
       "   \"based_on\": \"\", \"segments\": -1, \"sha256\": \"" +
           sha + "\"}]}",
       "versions[0].segments", "expected a count", 4},
      {"{\"schema\": 1, \"versions\": [{\"name\": \"../x\"}]}", "versions[0].name", "'/'", 1},
      {"{\"schema\": 1, \"versions\": [{\"name\": \"v1\", \"file\": \"elsewhere.csv\"}]}", "versions[0].file",
       "expected \"labels/v1.csv\"", 1},
      {"{\"schema\": 1, \"versions\": [{\"name\": \"v1\", \"file\": \"labels/v1.csv\", \"created\": \"\", "
       "\"based_on\": \"\", \"segments\": 1, \"sha256\": \"ABC\"}]}",
       "versions[0].sha256", "64 lower-case hex", 1},
      {"{\"schema\": 1,\n\"versions\": [{\"name\": \"v1\", \"file\": \"labels/v1.csv\", \"created\": \"\", "
       "\"based_on\": \"\", \"segments\": 1, \"sha256\": \"" +
           sha + "\"},\n{\"name\": \"v1\"}]}",
       "versions[1].name", "listed twice", 3},
  };
  for (const Case& c : cases) {
    WriteManifest(c.text);
    const InputError e = ManifestError(dir_);
    EXPECT_EQ(e.file(), file) << c.text;
    EXPECT_EQ(e.field(), c.field) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.words));
  }
}

TEST_F(LabelVersionsTest, SavingNextToABrokenManifestRefusesAndKeepsIt) {
  WriteManifest("{\"schema\": 1, \"versions\": 3}");
  EXPECT_THROW(SaveLabelVersion(dir_, "v1", SomeLabels(), ""), InputError);
  EXPECT_EQ(Slurp(Manifest()), "{\"schema\": 1, \"versions\": 3}");
  EXPECT_FALSE(fs::exists(dir_ / "labels" / "v1.csv"));
}

TEST_F(LabelVersionsTest, LoadingAnUnknownVersionNamesTheFileAndTheVersionsThereAre) {
  SaveLabelVersion(dir_, "v1", SomeLabels(), "");
  try {
    LoadLabelVersion(dir_, "v2", SmallStudy());
    ADD_FAILURE() << "loaded a missing version";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "labels" / "v2.csv").string());
    EXPECT_THAT(e.what(), HasSubstr("no label version 'v2' (versions: v1)"));
  }
  // A version that breaks the study's rules is refused as LoadLabels refuses it.
  SaveLabelVersion(dir_, "bad", {{"T9", Hand::kRight, Phase::kPick, 0.0, 0.4, "a0"}}, "v1");
  EXPECT_THROW(LoadLabelVersion(dir_, "bad", SmallStudy()), InputError);
}

TEST_F(LabelVersionsTest, ProvenanceNamesVersionFileAndDigest) {
  EXPECT_EQ(LabelsProvenanceOf(dir_, "").version, "default") << "no labels.csv: the default labels";
  EXPECT_EQ(LabelsProvenanceOf(dir_, "").file, "");
  SaveLabels(SomeLabels(), dir_ / "labels.csv");
  LabelsProvenance p = LabelsProvenanceOf(dir_, "");
  EXPECT_EQ(p.version, "");
  EXPECT_EQ(p.file, "labels.csv");
  EXPECT_EQ(p.sha256, Sha256OfFile(dir_ / "labels.csv"));

  const LabelVersion v = SaveLabelVersion(dir_, "v1", SomeLabels(), "labels.csv");
  p = LabelsProvenanceOf(dir_, "v1");
  EXPECT_EQ(p.version, "v1");
  EXPECT_EQ(p.file, "labels/v1.csv");
  EXPECT_EQ(p.sha256, v.sha256);
  EXPECT_THROW(LabelsProvenanceOf(dir_, "v2"), InputError);

  // A file given by path: a version's CSV is recognized, anything else keeps its path.
  p = LabelsProvenanceOfFile(dir_, dir_ / "labels" / ".." / "labels" / "v1.csv");
  EXPECT_EQ(p.version, "v1");
  EXPECT_EQ(p.file, "labels/v1.csv");
  p = LabelsProvenanceOfFile(dir_, dir_ / "labels.csv");
  EXPECT_EQ(p.version, "");
  EXPECT_EQ(p.file, "labels.csv");
  const fs::path outside = dir_.string() + "-outside.csv";
  SaveLabels(SomeLabels(), outside);
  p = LabelsProvenanceOfFile(dir_, outside);
  EXPECT_EQ(p.version, "");
  EXPECT_EQ(p.file, fs::weakly_canonical(outside).string());
  EXPECT_EQ(p.sha256, Sha256OfFile(outside));
  fs::remove(outside);
}

// Issue 22: a label file the study names is read only from inside its folder
// (symlinks resolved); the error names the file and never quotes what a file
// elsewhere holds.
TEST_F(LabelVersionsTest, LabelFilesThatLeadOutOfTheStudyFolderAreRefusedUnread) {
  const fs::path outside = dir_.string() + "-outside";
  fs::create_directories(outside);
  const std::string secret = "root:x:0:0:secret line";
  std::ofstream(outside / "secret.csv") << secret << "\n";
  const auto refused = [&](const std::function<void()>& call, const fs::path& file) {
    try {
      call();
      ADD_FAILURE() << "read " << file;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string());
      EXPECT_THAT(e.what(), HasSubstr("lies outside the study folder"));
      EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("secret")));
    }
  };
  // A version's CSV that is a symlink out: not listed, not loaded, no provenance.
  SaveLabelVersion(dir_, "v1", SomeLabels(), "");
  fs::create_symlink(outside / "secret.csv", dir_ / "labels" / "evil.csv");
  for (const LabelVersion& v : ListLabelVersions(dir_)) EXPECT_NE(v.name, "evil");
  refused([&] { LoadLabelVersion(dir_, "evil", SmallStudy()); }, dir_ / "labels" / "evil.csv");
  refused([&] { LabelsProvenanceOf(dir_, "evil"); }, dir_ / "labels" / "evil.csv");
  // labels.csv as a symlink out.
  fs::create_symlink(outside / "secret.csv", dir_ / "labels.csv");
  refused([&] { LabelsProvenanceOf(dir_, ""); }, dir_ / "labels.csv");
  // The manifest, and the whole labels/ folder, as symlinks out.
  fs::rename(Manifest(), dir_ / "manifest.json");
  fs::create_symlink(outside / "secret.csv", Manifest());
  refused([&] { ListLabelVersions(dir_); }, Manifest());
  refused([&] { SaveLabelVersion(dir_, "v2", SomeLabels(), ""); }, Manifest());
  fs::remove_all(dir_ / "labels");
  fs::create_symlink(outside, dir_ / "labels");
  refused([&] { ListLabelVersions(dir_); }, Manifest());
  refused([&] { SaveLabelVersion(dir_, "v2", SomeLabels(), ""); }, dir_ / "labels" / "v2.csv");
  EXPECT_FALSE(fs::exists(outside / "v2.csv")) << "nothing is written outside the study";
  fs::remove_all(outside);
}

}  // namespace
}  // namespace intentscope::study
