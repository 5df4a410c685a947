// TOST on samples without spread (r where every run collected everything): the means decide.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/declared.h"

namespace battswarm::analysis {
namespace {

TEST(TostFlat, EqualConstantSidesAreEquivalentAtAnyMargin) {
  const std::vector<double> a(10, 125.0), b(20, 125.0);
  for (double m : {0.01, 0.05, 0.10}) {
    const Tost t = tost(a, b, m, true);
    EXPECT_EQ(t.verdict, "equivalent") << m;
    EXPECT_EQ(t.p, 0.0);
    EXPECT_EQ(t.p_beyond_low, 1.0);
    EXPECT_EQ(t.p_beyond_high, 1.0);
  }
}

TEST(TostFlat, ConstantSidesBeyondTheMarginAreDifferentAndInsideEquivalent) {
  const std::vector<double> a(5, 100.0), b(5, 125.0);  // ratio 0.8
  EXPECT_EQ(tost(a, b, 0.10, true).verdict, "different");
  EXPECT_EQ(tost(a, b, 0.25, true).verdict, "equivalent");
  EXPECT_EQ(welch_one_sided(a, b, false), 0.0);
  EXPECT_EQ(welch_one_sided(a, b, true), 1.0);
  // one run a side is still too few to say anything
  EXPECT_TRUE(std::isnan(welch_one_sided({100.0}, {125.0}, false)));
  // spread on one side only keeps Welch's test
  const double p = welch_one_sided({99.0, 101.0, 100.0}, b, false);
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 0.01);
}

}  // namespace
}  // namespace battswarm::analysis
