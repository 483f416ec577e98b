#include "engine/common/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace intentscope {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intentscope-atomic-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReplacesWithoutLeavingTemporaries) {
  const fs::path file = dir_ / "labels.json";
  WriteFileAtomically(file, "first");
  EXPECT_EQ(Slurp(file), "first");
  WriteFileAtomically(file, "second, longer contents");
  EXPECT_EQ(Slurp(file), "second, longer contents");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(AtomicFileTest, FailureNamesThePathAndKeepsNothing) {
  const fs::path file = dir_ / "missing-dir" / "model.json";
  try {
    WriteFileAtomically(file, "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

// Ages a file or folder by `seconds` (its modification time).
void Age(const fs::path& p, int seconds) {
  fs::last_write_time(p, fs::last_write_time(p) - std::chrono::seconds(seconds));
}

TEST_F(AtomicFileTest, TheNextWriteRemovesStaleTemporariesOfKilledWriters) {
  const fs::path file = dir_ / "model.json";
  // What a writer killed before its rename leaves: one old, one fresh, one
  // old but still held by a (slow) live writer, and files that are not ours.
  for (const char* name : {"model.json.tmp-AbC123", "labels.csv.tmp-xY9z00", "model.json.tmp-FRESH1",
                           "held.json.tmp-LOCKED", "notes.tmp-12345", "data.tmp-ABCDEF.bak"})
    std::ofstream(dir_ / name) << "partial";
  fs::create_directories(dir_ / "folder.tmp-DIR123");
  for (const char* name : {"model.json.tmp-AbC123", "labels.csv.tmp-xY9z00", "held.json.tmp-LOCKED", "notes.tmp-12345",
                           "data.tmp-ABCDEF.bak", "folder.tmp-DIR123"})
    Age(dir_ / name, 2 * kStaleTemporarySeconds);
  const int held = ::open((dir_ / "held.json.tmp-LOCKED").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);

  WriteFileAtomically(file, "new");
  ::close(held);
  EXPECT_EQ(Slurp(file), "new");
  EXPECT_FALSE(fs::exists(dir_ / "model.json.tmp-AbC123"));
  EXPECT_FALSE(fs::exists(dir_ / "labels.csv.tmp-xY9z00"));  // any file's, in the folder written to
  EXPECT_TRUE(fs::exists(dir_ / "model.json.tmp-FRESH1"));   // perhaps a writer between mkstemp and flock
  EXPECT_TRUE(fs::exists(dir_ / "held.json.tmp-LOCKED"));    // a live writer's
  EXPECT_TRUE(fs::exists(dir_ / "notes.tmp-12345"));         // not mkstemp's six characters
  EXPECT_TRUE(fs::exists(dir_ / "data.tmp-ABCDEF.bak"));
  EXPECT_TRUE(fs::exists(dir_ / "folder.tmp-DIR123"));  // only files
}

TEST_F(AtomicFileTest, ADirectoryReplacementIsTheOldFolderOrTheNewOneAndNothingElse) {
  const fs::path study = dir_ / "study";
  fs::create_directories(study / "trials");
  std::ofstream(study / "study.json") << "old";
  {
    DirectoryReplacement r(study);
    EXPECT_EQ(r.target(), fs::canonical(study));
    EXPECT_EQ(r.staging().parent_path(), fs::canonical(dir_));
    WriteNewFile(r.staging() / "study.json", "new, uncommitted");
  }  // not committed: the old folder stays, the staging folder goes
  EXPECT_EQ(Slurp(study / "study.json"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);

  DirectoryReplacement r(study);
  WriteNewFile(r.staging() / "study.json", "new");
  fs::create_directories(r.staging() / "trials" / "T1");
  EXPECT_EQ(Slurp(study / "study.json"), "old");  // nothing seen before the commit
  r.Commit();
  EXPECT_EQ(Slurp(study / "study.json"), "new");
  EXPECT_TRUE(fs::is_directory(study / "trials" / "T1"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "the old folder is left";
  EXPECT_THROW(WriteNewFile(study / "study.json", "again"), std::runtime_error);  // never overwrites
}

TEST_F(AtomicFileTest, ADirectoryReplacementRemovesTheStagingFoldersOfKilledSaves) {
  const fs::path study = dir_ / "study";
  for (const char* name : {"study.tmp-OLD123", "study.tmp-NEW123", "other.tmp-OLD123"}) {
    fs::create_directories(dir_ / name / "trials");
    std::ofstream(dir_ / name / "study.json") << "half";
  }
  Age(dir_ / "study.tmp-OLD123", 2 * kStaleTemporarySeconds);
  Age(dir_ / "other.tmp-OLD123", 2 * kStaleTemporarySeconds);
  DirectoryReplacement r(study);
  WriteNewFile(r.staging() / "study.json", "new");
  r.Commit();
  EXPECT_FALSE(fs::exists(dir_ / "study.tmp-OLD123"));
  EXPECT_TRUE(fs::exists(dir_ / "study.tmp-NEW123"));  // perhaps another save, just started
  EXPECT_TRUE(fs::exists(dir_ / "other.tmp-OLD123"));  // another folder's
  EXPECT_EQ(Slurp(study / "study.json"), "new");
}

}  // namespace
}  // namespace intentscope
