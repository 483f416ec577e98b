#include "engine/importers/option_text.h"

#include <clocale>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace intentscope::importers {
namespace {

using ::testing::HasSubstr;

// The message of what `f` throws as std::invalid_argument ("" if nothing).
template <typename F>
std::string MessageOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(OptionTextTest, ObjectBoxIsANameAndThreeSizes) {
  const auto [name, size] = ParseObjectBox("coffee_pot=0.16,0.16,0.22", "--object-box");
  EXPECT_EQ(name, "coffee_pot");
  EXPECT_EQ(size, Eigen::Vector3d(0.16, 0.16, 0.22));
  // What std::stod took before the digits still reads: white space, a sign, an exponent.
  EXPECT_EQ(ParseObjectBox("a= 1,+2,3e-1", "--object-box").second, Eigen::Vector3d(1, 2, 0.3));
  EXPECT_EQ(ParseBoxSize("0x1p-3,-0x1p-2,\t-.5", "--hand-box"), Eigen::Vector3d(0.125, -0.25, -0.5));
  // The name is everything before the first '=', the sizes after it.
  EXPECT_EQ(ParseNamedValue("a=b=c", "--x"), (std::pair<std::string, std::string>{"a", "b=c"}));
}

TEST(OptionTextTest, ErrorsNameTheFieldAndQuoteTheValue) {
  EXPECT_EQ(MessageOf([] { ParseObjectBox("0.16,0.16,0.22", "--object-box"); }),
            "--object-box: expected NAME=…, got '0.16,0.16,0.22'");
  EXPECT_EQ(MessageOf([] { ParseObjectBox("=1,2,3", "--object-box"); }), "--object-box: expected NAME=…, got '=1,2,3'");
  EXPECT_EQ(MessageOf([] { ParseObjectBox("pot=0.1,x,0.2", "Object boxes, line 2"); }),
            "Object boxes, line 2: 'x' is not a number (in '0.1,x,0.2')");
  EXPECT_EQ(MessageOf([] { ParseObjectBox("pot=0.1,0.2", "--object-box"); }),
            "--object-box: expected 3 comma-separated numbers, got '0.1,0.2'");
  EXPECT_EQ(MessageOf([] { ParseBoxSize("0.1,0.2,", "--hand-box"); }),
            "--hand-box: '' is not a number (in '0.1,0.2,')");
  for (const char* bad : {"1,2,inf", "1,2,nan", "1,2,1e999", "1,2,3 ", "1,2,+-3", "1,2,0x", "1,2,0x-1"})
    EXPECT_THAT(MessageOf([bad] { ParseBoxSize(bad, "--hand-box"); }), HasSubstr("is not a number")) << bad;
}

TEST(OptionTextTest, PlaceRegionIsACentreAndASizeInHot3dWorld) {
  const PlaceRegion r = ParsePlaceRegion("tray=0.1,-0.2,0.3,0.4,0.5,0.06", "--place-region");
  EXPECT_EQ(r.id, "tray");
  EXPECT_EQ(r.pose.position, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_TRUE(r.pose.orientation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_EQ(r.size, Eigen::Vector3d(0.4, 0.5, 0.06));
  EXPECT_EQ(MessageOf([] { ParsePlaceRegion("tray=0,0,0,1,1", "--place-region"); }),
            "--place-region: expected 6 comma-separated numbers, got '0,0,0,1,1'");
}

TEST(OptionTextTest, ClockOffsetIsDerivedOrAnInteger) {
  EXPECT_EQ(ParseClockOffset("derived", "--clock-offset-ns"), std::nullopt);
  EXPECT_EQ(ParseClockOffset("56833060906627", "--clock-offset-ns"), 56833060906627);
  EXPECT_EQ(ParseClockOffset("-12", "--clock-offset-ns"), -12);
  for (const char* bad : {"", "1.5", "12ns", "99999999999999999999", "derive"})
    EXPECT_EQ(MessageOf([bad] { ParseClockOffset(bad, "--clock-offset-ns"); }),
              std::string("--clock-offset-ns: expected an integer or 'derived', got '") + bad + "'")
        << bad;
}

// The desktop tool runs under the user's LC_NUMERIC (Qt sets it from the
// environment); a decimal comma locale must not turn "0.16" into an error.
TEST(OptionTextTest, NumbersDoNotDependOnTheCLocale) {
  const std::string before = std::setlocale(LC_NUMERIC, nullptr);
  const char* german = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE"})
    if ((german = std::setlocale(LC_NUMERIC, name)) != nullptr) break;
  if (german == nullptr) GTEST_SKIP() << "no German locale installed (locale -a)";
  const Eigen::Vector3d size = ParseBoxSize("0.16,0.16,0.22", "--hand-box");
  std::setlocale(LC_NUMERIC, before.c_str());
  EXPECT_EQ(size, Eigen::Vector3d(0.16, 0.16, 0.22));
}

}  // namespace
}  // namespace intentscope::importers
