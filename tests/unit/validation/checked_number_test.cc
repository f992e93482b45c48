// Checked numbers: NaN, infinities and out-of-range values refused with a message that names
// the setting and the range; in-range values, bounds included or not as the range says, accepted.
#include "idl/validation/checked_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "idl/validation/cli_checks.h"

namespace pmesh::validation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(CheckedNumber, NanAndInfinitiesAreNeverInRange) {
  const Range r = Range::closed(-1e300, 1e300);
  EXPECT_FALSE(r.contains(kNan));
  EXPECT_FALSE(r.contains(kInf));
  EXPECT_FALSE(r.contains(-kInf));
  EXPECT_TRUE(r.contains(0));
}

TEST(CheckedNumber, BoundsFollowTheRange) {
  EXPECT_TRUE(Range::closed(0, 5).contains(0));
  EXPECT_TRUE(Range::closed(0, 5).contains(5));
  EXPECT_FALSE(Range::above(0, 5).contains(0));
  EXPECT_TRUE(Range::above(0, 5).contains(1e-9));
  EXPECT_FALSE(Range::closed(0, 5).contains(5.0000001));
  EXPECT_EQ(Range::above(0, 60, "s").describe(), "(0, 60] s");
  EXPECT_EQ(Range::closed(0.1, 5, "m").describe(), "[0.1, 5] m");
}

TEST(CheckedNumber, TheErrorNamesTheSettingValueAndRange) {
  try {
    check_number("--emergency-stop", kNan, Range::closed(0.1, 5, "m"));
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--emergency-stop: nan is not a finite number within [0.1, 5] m");
  }
  EXPECT_EQ(check_number("x", 2.5, Range::closed(0, 5)), 2.5);
}

TEST(CheckedNumber, SecondsBecomeNanosecondsWithoutOverflow) {
  const Range r = Range::closed(0, 1e9, "s");
  EXPECT_EQ(checked_seconds("--duration", 1.5, r).count(), 1500000000);
  EXPECT_EQ(checked_seconds("--duration", 1e9, r).count(), 1000000000000000000);
  EXPECT_THROW(checked_seconds("--duration", 1e10, r), std::invalid_argument);
  EXPECT_THROW(checked_seconds("--duration", kNan, r), std::invalid_argument);
}

// The CLI11 side: what a user types, refused at parse time with the flag's name.
int parse(std::vector<std::string> args, double& value, std::string* error = nullptr) {
  CLI::App app{"test"};
  add_checked_option(app, "--x", value, "a value", Range::closed(0, 5, "m"));
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
    return 0;
  } catch (const CLI::ParseError& e) {
    if (error) *error = e.what();
    return e.get_exit_code();
  }
}

TEST(CheckedOption, RefusesNanInfNegativeHugeAndText) {
  for (const char* bad :
       {"nan", "NaN", "inf", "-inf", "-1", "1e300", "1e999", "5.01", "abc", "0x1p999", "3m"}) {
    double v = 1;
    std::string error;
    EXPECT_NE(parse({std::string("--x=") + bad}, v, &error), 0) << bad;
    EXPECT_NE(error.find("--x"), std::string::npos) << error;
    EXPECT_NE(error.find("[0, 5] m"), std::string::npos) << error;
    EXPECT_EQ(v, 1) << bad;
  }
}

TEST(CheckedOption, AcceptsValuesInRange) {
  for (const char* good : {"0", "5", "2.5", "1e-3"}) {
    double v = -1;
    EXPECT_EQ(parse({std::string("--x=") + good}, v), 0) << good;
    EXPECT_TRUE(v >= 0 && v <= 5) << good;
  }
}

TEST(CheckedOption, HelpShowsTheRange) {
  CLI::App app{"test"};
  double v = 1;
  add_checked_option(app, "--x", v, "a value", Range::closed(0, 5, "m"));
  EXPECT_NE(app.help().find("within [0, 5] m"), std::string::npos) << app.help();
}

}  // namespace
}  // namespace pmesh::validation
