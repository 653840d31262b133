// text::count_noun: the one way messages and pages state a count with its noun.
#include "text/count_noun.hpp"

#include <gtest/gtest.h>

namespace mocapkf::text {
namespace {

TEST(CountNoun, OneIsSingularEveryOtherCountPlural) {
  EXPECT_EQ(count_noun(1, "clip"), "1 clip");
  EXPECT_EQ(count_noun(0, "clip"), "0 clips");
  EXPECT_EQ(count_noun(2, "failure"), "2 failures");
  EXPECT_EQ(count_noun(25340, "clip"), "25340 clips");
}

}  // namespace
}  // namespace mocapkf::text
