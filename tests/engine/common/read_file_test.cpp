#include "engine/common/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/common/input_error.h"

namespace intentscope {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ReadFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("intentscope-read-file-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Error(const fs::path& path, std::uintmax_t limit = kMaxTableFileBytes) {
    std::string out;
    try {
      ReadRegularFile(path, out, limit);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(ReadFileTest, ReadsARegularFileWholeIntoTheReusedBuffer) {
  std::ofstream(dir_ / "a.csv") << "t\n0\n";
  std::string out = "previous contents, longer";
  ReadRegularFile(dir_ / "a.csv", out, kMaxTableFileBytes);
  EXPECT_EQ(out, "t\n0\n");
}

TEST_F(ReadFileTest, RefusesWhatIsNotARegularFileBeforeReading) {
  EXPECT_THAT(Error(dir_), HasSubstr("a directory (expected a regular file)"));  // was std::bad_alloc
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_THAT(Error(dir_ / "fifo"), HasSubstr("a FIFO"));  // used to wait for a writer forever
  fs::create_symlink("/dev/zero", dir_ / "zero");
  EXPECT_THAT(Error(dir_ / "zero"), HasSubstr("a device"));  // used to read 4.3 GB
  EXPECT_THAT(Error(dir_ / "missing"), HasSubstr("cannot open file: No such file or directory"));
}

TEST_F(ReadFileTest, RefusesAFileBeyondTheLimitWithoutReadingIt) {
  const fs::path big = dir_ / "big.csv";
  std::ofstream(big).close();
  fs::resize_file(big, kMaxTableFileBytes + 1);  // sparse: nothing is written
  EXPECT_THAT(Error(big), HasSubstr("larger than the limit of 256 MiB"));
  EXPECT_THAT(Error(big, kMaxJsonFileBytes), HasSubstr("limit of 64 MiB"));
}

}  // namespace
}  // namespace intentscope
