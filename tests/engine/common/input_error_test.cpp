#include "engine/common/input_error.h"

#include <gtest/gtest.h>

namespace intentscope {
namespace {

TEST(InputErrorTest, MessageNamesFileLineColumnAndField) {
  const InputError e("study/P01/trial_003.csv", 17, 4, "gaze_dir_x", "not a number: 'abc'");
  EXPECT_STREQ(e.what(), "study/P01/trial_003.csv:17:4 (gaze_dir_x): not a number: 'abc'");
  EXPECT_EQ(e.line(), 17u);
  EXPECT_EQ(e.column(), 4u);
  EXPECT_EQ(e.field(), "gaze_dir_x");
}

TEST(InputErrorTest, OmitsWhatIsNotKnown) {
  EXPECT_STREQ(InputError("m.json", 0, 0, "transmat", "rows must sum to 1").what(),
               "m.json (transmat): rows must sum to 1");
  EXPECT_STREQ(InputError("", 0, 0, "", "empty").what(), "<input>: empty");
}

TEST(InputErrorTest, ExcerptShortensAtACharacterBoundary) {
  EXPECT_EQ(Excerpt("short"), "short");
  EXPECT_EQ(Excerpt(std::string(80, 'x')), std::string(80, 'x'));
  EXPECT_EQ(Excerpt(std::string(81, 'x')), std::string(80, 'x') + "…");
  EXPECT_EQ(Excerpt("ääää", 2), "ää…");  // two bytes each: never half a character
}

TEST(InputErrorTest, AHugeFieldOrProblemNeverEndsUpWhole) {
  const InputError e("f.csv", 2, 3, std::string(10'000'000, 'c'), "bad: " + std::string(10'000'000, 'v'));
  EXPECT_LT(std::string(e.what()).size(), 1200u);
  EXPECT_EQ(e.field(), std::string(kMaxQuotedChars, 'c') + "…");
}

}  // namespace
}  // namespace intentscope
