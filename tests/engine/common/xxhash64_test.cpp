#include "engine/common/xxhash64.h"

#include <string>

#include <gtest/gtest.h>

namespace intentscope {
namespace {

// Oracle: xxhsum 0.8.1 (Debian 12 package `xxhash`), `xxhsum -H1 FILE` on
// files holding exactly these bytes (printf '%s' … > FILE; the last one
// written by Python: bytes(range(256)) * 4 + b"xyz").
TEST(XxHash64Test, MatchesTheReferenceImplementation) {
  EXPECT_EQ(XxHash64Hex(""), "ef46db3751d8e999");
  EXPECT_EQ(XxHash64Hex("a"), "d24ec4f1a98c6e5b");
  EXPECT_EQ(XxHash64Hex("abc"), "44bc2cf5ad770999");
  EXPECT_EQ(XxHash64Hex("Nobody inspects the spammish repetition"), "fbcea83c8a378bf1");  // 39 bytes: the 32-byte loop
  std::string bytes;
  for (int r = 0; r < 4; ++r)
    for (int b = 0; b < 256; ++b) bytes.push_back(static_cast<char>(b));
  bytes += "xyz";
  EXPECT_EQ(XxHash64Hex(bytes), "e146cb31b65bc21a");
  EXPECT_EQ(XxHash64(""), 0xef46db3751d8e999ULL);
}

TEST(XxHash64Test, EveryByteAndTheSeedMatter) {
  const std::string a(1000, 'a');
  std::string b = a;
  b[517] = 'b';
  EXPECT_NE(XxHash64(a), XxHash64(b));
  EXPECT_NE(XxHash64(a, 1), XxHash64(a, 2));
  EXPECT_NE(XxHash64(a.substr(0, 999)), XxHash64(a));
}

}  // namespace
}  // namespace intentscope
