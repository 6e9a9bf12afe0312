#include "core/number_list.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace kw {
namespace {

TEST(NumberList, ParsesExactlyTheCount) {
  EXPECT_EQ(parse_number_list("0.1,-0.2,.3", 3, "--P", "x,y,z"),
            (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_THROW(parse_number_list("1,2", 3, "--P", "x,y,z"), InputError);
  EXPECT_THROW(parse_number_list("1,2,3,4", 3, "--P", "x,y,z"), InputError);
}

TEST(NumberList, RejectsWordsAndNonFiniteValuesNamingTheOption) {
  try {
    parse_number_list("1,x,3", 3, "--push", "F,D,E");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--push");
  }
  EXPECT_THROW(parse_number_list("1,nan,3", 3, "--P", "x,y,z"), InputError);
  EXPECT_THROW(parse_number_list("1,inf,3", 3, "--P", "x,y,z"), InputError);
  EXPECT_THROW(parse_number_list("1,2x,3", 3, "--P", "x,y,z"), InputError);
}

TEST(NumberList, TakesSpacesAroundNumbersButNotAnEmptyField) {
  EXPECT_EQ(parse_number_list("0.1, -0.2 , 0", 3, "--P", "x,y,z"),
            (std::vector<double>{0.1, -0.2, 0.0}));
  EXPECT_THROW(parse_number_list("1,2,", 3, "--P", "x,y,z"), InputError);
  EXPECT_THROW(parse_number_list("1,,3", 3, "--P", "x,y,z"), InputError);
  EXPECT_THROW(parse_number_list("", 3, "--P", "x,y,z"), InputError);
}

TEST(ParseNumber, ReadsWholeWordsAndSaysWhyNot) {
  double v = 0;
  EXPECT_EQ(parse_number("+1.5", v), NumberStatus::kOk);
  EXPECT_EQ(v, 1.5);
  EXPECT_EQ(parse_number(".0083333", v), NumberStatus::kOk);
  EXPECT_EQ(v, 0.0083333);
  EXPECT_EQ(parse_number("-2e-3", v), NumberStatus::kOk);
  EXPECT_EQ(v, -2e-3);
  EXPECT_EQ(parse_number("inf", v), NumberStatus::kNotFinite);
  EXPECT_TRUE(std::isinf(v));
  EXPECT_EQ(parse_number("nan", v), NumberStatus::kNotFinite);
  EXPECT_EQ(parse_number("1e999", v), NumberStatus::kOutOfRange);
  EXPECT_EQ(parse_number("", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_number("+", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_number("+-1", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_number("1.5x", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_number(" 1", v), NumberStatus::kNotANumber);
  EXPECT_EQ(parse_number("0x10", v), NumberStatus::kNotANumber);
}

}  // namespace
}  // namespace kw
