#include "engine/sim/demo_study.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "engine/study/study_io.h"
#include "tests/support/shared_data.h"

namespace intentscope::sim {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable for the scope of a test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(DemoStudyDirTest, FollowsXdgDataHomeThenHome) {
  {
    ScopedEnv xdg("XDG_DATA_HOME", "/data/xdg");
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(DemoStudyDir(), fs::path("/data/xdg/intentscope/demo-study"));
  }
  {
    ScopedEnv xdg("XDG_DATA_HOME", "");
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(DemoStudyDir(), fs::path("/home/someone/.local/share/intentscope/demo-study"));
  }
  {
    ScopedEnv xdg("XDG_DATA_HOME", "relative/not/allowed");
    ScopedEnv home("HOME", "/home/someone");
    EXPECT_EQ(DemoStudyDir(), fs::path("/home/someone/.local/share/intentscope/demo-study"));
  }
  {
    ScopedEnv xdg("XDG_DATA_HOME", nullptr);
    ScopedEnv home("HOME", nullptr);
    EXPECT_THROW(DemoStudyDir(), std::runtime_error);
  }
}

class EnsureDemoStudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("intentscope-demo-test-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    options_.scene = LoadDefaultScene(intentscope::testing::ResourceDir() / "scenes/pick-place-12.json");
    options_.participants = 1;
    options_.trials_per_block = 2;
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  SimulationOptions options_;
};

TEST_F(EnsureDemoStudyTest, GeneratesOnceAndLeavesNoTemporaries) {
  const fs::path dir = root_ / "intentscope" / "demo-study";
  EXPECT_EQ(EnsureDemoStudy(dir, options_), dir);
  ASSERT_TRUE(fs::exists(dir / study::kManifestFileName));
  const study::LoadedStudy loaded = study::LoadStudy(dir);
  EXPECT_EQ(loaded.study.TrialCount(), 8u);
  EXPECT_EQ(loaded.labels.size(), 16u);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir.parent_path())) ++entries, (void)e;
  EXPECT_EQ(entries, 1) << "only demo-study itself, no .tmp-/.old- siblings";
  // Second call: nothing is rewritten.
  const auto stamp = fs::last_write_time(dir / study::kManifestFileName);
  EnsureDemoStudy(dir, options_);
  EXPECT_EQ(fs::last_write_time(dir / study::kManifestFileName), stamp);
}

TEST_F(EnsureDemoStudyTest, ReplacesAnIncompleteOrOutdatedDirectory) {
  const fs::path dir = root_ / "demo-study";
  fs::create_directories(dir);
  { std::ofstream(dir / "half-written.csv") << "t,x\n0,"; }
  EnsureDemoStudy(dir, options_);
  EXPECT_FALSE(fs::exists(dir / "half-written.csv"));
  EXPECT_EQ(study::LoadStudy(dir).study.TrialCount(), 8u);
  options_.trials_per_block = 1;  // different options: regenerated
  EnsureDemoStudy(dir, options_);
  EXPECT_EQ(study::LoadStudy(dir).study.TrialCount(), 4u);
}

}  // namespace
}  // namespace intentscope::sim
