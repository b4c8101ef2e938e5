#include "core/util/natural_sort.h"

#include <gtest/gtest.h>

namespace chiro::util {
namespace {

TEST(NaturalSort, NumbersCompareByValue) {
  std::vector<std::string> names = {"cam_10", "cam_2", "cam_1", "cam_9", "cam_21", "cam_11"};
  NaturalSort(names);
  EXPECT_EQ(names, (std::vector<std::string>{"cam_1", "cam_2", "cam_9", "cam_10", "cam_11", "cam_21"}));
}

TEST(NaturalSort, MixedTextAndLeadingZeros) {
  std::vector<std::string> names = {"B2", "a10", "a2", "a02", "A1", "b1"};
  NaturalSort(names);
  EXPECT_EQ(names, (std::vector<std::string>{"A1", "a2", "a02", "a10", "b1", "B2"}));
}

TEST(NaturalSort, IsAStrictWeakOrder) {
  EXPECT_FALSE(NaturalLess("cam1", "cam1"));
  EXPECT_TRUE(NaturalLess("cam", "cam1"));
  EXPECT_FALSE(NaturalLess("cam1", "cam"));
  EXPECT_TRUE(NaturalLess("cam9", "cam10"));
  EXPECT_FALSE(NaturalLess("cam10", "cam9"));
  // Digit runs longer than any integer type still compare by value.
  EXPECT_TRUE(NaturalLess("x99999999999999999999999", "x100000000000000000000000"));
}

}  // namespace
}  // namespace chiro::util
