// Eqs. 4-6 with the spec's clamps, critical point and endgames, against hand-computed values.
// Defaults (Table 2 + spec): w1 0.3, w2 0.1, w3 0.005, w1C 0.2, w2C 0.1, w3C 0.005,
// EL_min 0.1, C_min 0.05.
#include <gtest/gtest.h>

#include "sim/adaptive_battery.h"
#include "sim/rng.h"

namespace battswarm {
namespace {

constexpr double kTol = 1e-12;
const AdaptiveConfig kCfg{};

AdaptResult adapt(Endgame e, Thresholds before, double dE, int f, int v) {
  return adapt_thresholds(kCfg, e, before, {dE, f, v});
}

void expect_thresholds(const Thresholds& t, double EL, double C, double EU, bool eee) {
  EXPECT_NEAR(t.EL, EL, kTol);
  EXPECT_NEAR(t.C, C, kTol);
  EXPECT_NEAR(t.EU, EU, kTol);
  EXPECT_EQ(t.eee, eee);
}

TEST(AdaptiveBattery, SuccessThatFinishedEarlyShrinksBoth) {
  // m = max(0, 0.5 - 0.2) = 0.3; E^L = 0.3 - 0.3*0.3 = 0.21; C = 0.5 - 0.2*1*0.3 = 0.44
  const AdaptResult r = adapt(Endgame::Well, {0.3, 0.5, 0.8, false}, 0.2, 1, 0);
  expect_thresholds(r.after, 0.21, 0.44, 0.65, false);
  EXPECT_FALSE(r.entered_eee);
  EXPECT_FALSE(r.retire);
}

TEST(AdaptiveBattery, FailureWithEncountersEq5HasNoFFactorOnM) {
  // m = max(0, 0.5 - 0.4) = 0.1
  // E^L = 0.3 - 0.3*0.1 + 0.1*1 + 0.005*10 = 0.42   (Eq. 5: the m term applies although f = 0)
  // C   = 0.5 - 0.2*0*0.1 + 0.1*1 + 0.005*10 = 0.65 (Eq. 4: f = 0 removes the m term)
  // E^U = 1.07 >= 1: critical point, E^U = 1, C = 1 - 0.42 = 0.58, EEE
  const AdaptResult r = adapt(Endgame::Well, {0.3, 0.5, 0.8, false}, 0.4, 0, 10);
  expect_thresholds(r.after, 0.42, 0.58, 1.0, true);
  EXPECT_TRUE(r.entered_eee);
}

TEST(AdaptiveBattery, CriticalPointExactlyAtOne) {
  // m = max(0, 0.5 - 0.6) = 0; E^L = 0.4, C = 0.6, E^U = 1.0: reaching 1 enters EEE
  const AdaptResult r = adapt(Endgame::Null, {0.3, 0.5, 0.8, false}, 0.6, 0, 0);
  expect_thresholds(r.after, 0.4, 0.6, 1.0, true);
  EXPECT_TRUE(r.entered_eee);
  EXPECT_FALSE(r.retire);  // Null retirement is the controller's (on entering EEE), not this flag
}

TEST(AdaptiveBattery, ClampELMin) {
  // m = 0.5; E^L = 0.12 - 0.15 = -0.03 -> 0.1; C = 0.5 - 0.2*0.5 = 0.4; E^U = 0.5
  const AdaptResult r = adapt(Endgame::Well, {0.12, 0.5, 0.62, false}, 0.0, 1, 0);
  expect_thresholds(r.after, 0.1, 0.4, 0.5, false);
  EXPECT_NEAR(r.EL_unclamped, -0.03, kTol);
}

TEST(AdaptiveBattery, ClampCMin) {
  // m = 0.06; E^L = 0.3 - 0.018 = 0.282; C = 0.06 - 0.2*0.06 = 0.048 -> 0.05; E^U = 0.332
  const AdaptResult r = adapt(Endgame::Well, {0.3, 0.06, 0.36, false}, 0.0, 1, 0);
  expect_thresholds(r.after, 0.282, 0.05, 0.332, false);
}

TEST(AdaptiveBattery, ClampELMaxThenCriticalPoint) {
  // m = max(0, 0.05 - 0.1) = 0; E^L = 0.9 + 0.1 = 1.0 -> 1 - C_min = 0.95; C = 0.15;
  // E^U = 1.1 -> 1, C = 1 - 0.95 = 0.05 (= C_min, the E^L clamp keeps room for it)
  const Thresholds before{0.9, 0.05, 0.95, false};
  const AdaptResult well = adapt(Endgame::Well, before, 0.1, 0, 0);
  expect_thresholds(well.after, 0.95, 0.05, 1.0, true);
  EXPECT_FALSE(well.retire);
  // the same update under Ill: unclamped E^L 1.0 reached 1 - C_min, so the robot retires
  const AdaptResult ill = adapt(Endgame::Ill, before, 0.1, 0, 0);
  expect_thresholds(ill.after, 0.95, 0.05, 1.0, true);
  EXPECT_NEAR(ill.EL_unclamped, 1.0, kTol);
  EXPECT_TRUE(ill.retire);
}

TEST(AdaptiveBattery, WellAndNullFrozenInEndgame) {
  const Thresholds before{0.42, 0.58, 1.0, true};
  for (Endgame e : {Endgame::Well, Endgame::Null}) {
    const AdaptResult r = adapt(e, before, 0.05, 1, 40);
    expect_thresholds(r.after, 0.42, 0.58, 1.0, true);
    EXPECT_FALSE(r.entered_eee);
    EXPECT_FALSE(r.retire);
  }
}

TEST(AdaptiveBattery, IllKeepsAdaptingELInEndgame) {
  const Thresholds before{0.5, 0.5, 1.0, true};
  // m = max(0, 0.5 - 0.45) = 0.05; E^L = 0.5 - 0.015 + 0.1 + 0.01 = 0.595; C = 0.405; E^U 1
  AdaptResult r = adapt(Endgame::Ill, before, 0.45, 0, 2);
  expect_thresholds(r.after, 0.595, 0.405, 1.0, true);
  EXPECT_FALSE(r.retire);
  EXPECT_FALSE(r.entered_eee);  // already in it
  // success: m = 0.3; E^L = 0.5 - 0.09 = 0.41; C = 0.59
  r = adapt(Endgame::Ill, before, 0.2, 1, 0);
  expect_thresholds(r.after, 0.41, 0.59, 1.0, true);
  // E^L clamp in the endgame: m = 0.5, E^L = 0.2 - 0.15 = 0.05 -> 0.1, C = 0.9
  r = adapt(Endgame::Ill, {0.2, 0.8, 1.0, true}, 0.3, 1, 0);
  expect_thresholds(r.after, 0.1, 0.9, 1.0, true);
}

TEST(AdaptiveBattery, IllRetiresWhenELReachesOneMinusCMin) {
  // m = 0 (dE 0.2 > C 0.15); E^L = 0.85 + 0.1 = 0.95 = 1 - C_min: reaches it, retires
  AdaptResult r = adapt(Endgame::Ill, {0.85, 0.15, 1.0, true}, 0.2, 0, 0);
  EXPECT_TRUE(r.retire);
  expect_thresholds(r.after, 0.95, 0.05, 1.0, true);
  // E^L = 0.84 + 0.1 = 0.94 < 0.95: keeps foraging with C = 0.06
  r = adapt(Endgame::Ill, {0.84, 0.16, 1.0, true}, 0.2, 0, 0);
  EXPECT_FALSE(r.retire);
  expect_thresholds(r.after, 0.94, 0.06, 1.0, true);
}

TEST(AdaptiveBattery, InitialThresholds) {
  expect_thresholds(initial_thresholds(kCfg), 0.3, 0.5, 0.8, false);
  AdaptiveConfig c;
  c.EL_init = 0.9;  // 0.9 + 0.5 > 1: E^U capped at 1, C = 0.1; EEE waits for an update
  expect_thresholds(initial_thresholds(c), 0.9, 0.1, 1.0, false);
  c.EL_init = 0.05;  // below EL_min
  c.C_init = 0.01;   // below C_min
  expect_thresholds(initial_thresholds(c), 0.1, 0.05, 0.15, false);
}

// Property: over random round inputs and random weights, every update keeps
// EL_min <= E^L <= 1 - C_min, C >= C_min, all three in [0, 1], E^U = E^L + C, EEE for good.
TEST(AdaptiveBattery, PropertyThresholdsStayInTheBattery) {
  Rng rng(2024, 0);
  int entered = 0, retired = 0;
  for (int robot = 0; robot < 2000; ++robot) {
    AdaptiveConfig c;
    c.w1 = rng.uniform(0, 0.6);
    c.w2 = rng.uniform(0, 0.3);
    c.w3 = rng.uniform(0, 0.02);
    c.w1C = rng.uniform(0, 0.6);
    c.w2C = rng.uniform(0, 0.3);
    c.w3C = rng.uniform(0, 0.02);
    c.C_min = rng.uniform(0, 0.3);
    c.EL_min = rng.uniform(0, 1.0 - c.C_min);
    c.EL_init = rng.uniform(0, 1);
    c.C_init = rng.uniform(0, 1);
    const Endgame e = Endgame(rng.below(3));
    Thresholds t = initial_thresholds(c);
    for (int round = 0; round < 100; ++round) {
      const RoundInputs in{rng.uniform(-0.1, 1.1), int(rng.below(2)), int(rng.below(300))};
      const AdaptResult r = adapt_thresholds(c, e, t, in);
      const Thresholds& a = r.after;
      for (double x : {a.EL, a.C, a.EU}) {
        ASSERT_GE(x, 0.0);
        ASSERT_LE(x, 1.0);
      }
      ASSERT_NEAR(a.EU, a.EL + a.C, 1e-12);
      ASSERT_GE(a.EL, c.EL_min);
      ASSERT_LE(a.EL, 1.0 - c.C_min);
      ASSERT_GE(a.C, c.C_min - 1e-12);
      ASSERT_TRUE(!t.eee || a.eee);              // the endgame is for good
      ASSERT_EQ(a.eee, a.EU == 1.0);             // E^U = 1 exactly in it, below 1 outside it
      ASSERT_EQ(r.entered_eee, !t.eee && a.eee);
      ASSERT_TRUE(!r.retire || (e == Endgame::Ill && a.eee));
      if (t.eee && e != Endgame::Ill) {          // Well and Null: frozen
        ASSERT_EQ(a.EL, t.EL);
        ASSERT_EQ(a.C, t.C);
      }
      entered += r.entered_eee;
      retired += r.retire;
      t = a;
    }
  }
  // the inputs reach the interesting branches, so the assertions above were exercised on them
  EXPECT_GT(entered, 1000);
  EXPECT_GT(retired, 100);
}

}  // namespace
}  // namespace battswarm
