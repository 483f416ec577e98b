#include "engine/common/sha256.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace intentscope {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The vectors of FIPS 180-4's examples (NIST CSRC "SHA256.pdf",
// "SHA2_Additional.pdf") and of `printf '' | sha256sum`.
constexpr const char* kEmpty = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";
constexpr const char* kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
constexpr const char* kTwoBlocks = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";
constexpr const char* kMillionA = "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";

fs::path TempFile(const std::string& stem) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / (stem + "-" + info->name() + "-" + std::to_string(::getpid()));
}

TEST(Sha256Test, KnownVectors) {
  EXPECT_EQ(Sha256Hex(""), kEmpty);
  EXPECT_EQ(Sha256Hex("abc"), kAbc);
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"), kTwoBlocks);
}

TEST(Sha256Test, AFileHashesLikeItsBytesAcrossReadChunks) {
  const fs::path file = TempFile("intentscope-sha256");
  std::ofstream(file, std::ios::binary) << std::string(1'000'000, 'a');  // ~15 read chunks of 64 KiB
  EXPECT_EQ(Sha256OfFile(file), kMillionA);
  std::ofstream(file, std::ios::binary | std::ios::trunc).flush();
  EXPECT_EQ(Sha256OfFile(file), kEmpty);
  fs::remove(file);
}

TEST(Sha256Test, AnUnreadableFileIsNamed) {
  const fs::path missing = TempFile("intentscope-sha256-missing");
  try {
    Sha256OfFile(missing);
    ADD_FAILURE() << "hashed a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
  }
  const fs::path dir = fs::temp_directory_path();
  EXPECT_THROW(Sha256OfFile(dir), std::runtime_error) << "a directory is not a file";
}

}  // namespace
}  // namespace intentscope
