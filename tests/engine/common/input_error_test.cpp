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

}  // namespace
}  // namespace intentscope
