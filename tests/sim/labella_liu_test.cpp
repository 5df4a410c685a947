// Labella's leave probability and Liu's searching-time limit, updated once per round.
// Labella defaults: P_init 0.033, delta 0.005, P in [0.0015, 0.05].
// Liu defaults: T_s 800 s in [100, 800] s, steps 20 s per encounter, +40 s success, -80 s failure.
#include <gtest/gtest.h>

#include <vector>

#include "sim/labella_liu.h"

namespace battswarm {
namespace {

TEST(Labella, PSequenceForSuccessesAndFailures) {
  const LabellaConfig c{};
  // pattern and the hand-computed P after each round:
  //   S s=1 0.033+0.005=0.038   S s=2 +0.010=0.048   F g=1 -0.005=0.043   F g=2 -0.010=0.033
  //   F g=3 -0.015=0.018        S s=1 +0.005=0.023   S s=2 +0.010=0.033   S s=3 +0.015=0.048
  //   S s=4 +0.020=0.068->0.05  F g=1 0.045  F g=2 0.035  F g=3 0.020  F g=4 0.000->0.0015
  //   S s=1 0.0015+0.005=0.0065
  const std::vector<bool> pattern = {true, true, false, false, false, true, true, true,
                                     true, false, false, false, false, true};
  const std::vector<double> P = {0.038, 0.048, 0.043, 0.033, 0.018, 0.023, 0.033,
                                 0.048, 0.05,  0.045, 0.035, 0.020, 0.0015, 0.0065};
  const std::vector<int> runs = {1, 2, 1, 2, 3, 1, 2, 3, 4, 1, 2, 3, 4, 1};
  LabellaState s{c.P_init, 0, 0};
  for (size_t i = 0; i < pattern.size(); ++i) {
    s = labella_update(c, s, pattern[i]);
    EXPECT_NEAR(s.P, P[i], 1e-12) << "round " << i;
    EXPECT_EQ(pattern[i] ? s.successes : s.failures, runs[i]) << "round " << i;
    EXPECT_EQ(pattern[i] ? s.failures : s.successes, 0) << "round " << i;
  }
}

TEST(Liu, TsSequence) {
  const LiuConfig c{};
  struct Round {
    int v, f;
    double Ts;
  };
  const std::vector<Round> rounds = {
      {0, 1, 800},   // 800 + 40 = 840 -> 800
      {3, 0, 660},   // 800 - 60 - 80
      {1, 1, 680},   // 660 - 20 + 40
      {0, 0, 600}, {0, 0, 520}, {0, 0, 440}, {0, 0, 360}, {0, 0, 280}, {0, 0, 200}, {0, 0, 120},
      {0, 0, 100},   // 120 - 80 = 40 -> 100
      {10, 1, 100},  // 100 - 200 + 40 = -60 -> 100
      {0, 1, 140},   // 100 + 40
  };
  double Ts = c.Ts_init_s;
  for (size_t i = 0; i < rounds.size(); ++i) {
    Ts = liu_update(c, Ts, rounds[i].v, rounds[i].f);
    EXPECT_NEAR(Ts, rounds[i].Ts, 1e-9) << "round " << i;
  }
}

TEST(Liu, LimitInTicks) {
  EXPECT_EQ(liu_limit_ticks(800.0, 0.2), 4000);
  EXPECT_EQ(liu_limit_ticks(660.0, 0.2), 3300);
  EXPECT_EQ(liu_limit_ticks(100.1, 0.2), 501);  // 500.5 ticks: the limit is reached in tick 501
  EXPECT_EQ(liu_limit_ticks(100.0, 1.0 / 5.0), 500);
}

}  // namespace
}  // namespace battswarm
