// Robot behaviour states and the fixed-point energy unit shared by controllers, world and outputs.
#pragma once

#include <cmath>
#include <cstdint>

namespace battswarm {

enum class RobotState : uint8_t {
  Searching = 0,  // correlated random walk looking for resources
  Collecting,     // stopped at a resource, trying to pick it up
  Retreating,     // phototaxis to the nest, with or without a resource
  Charging,       // in the nest, waiting out the nest delay before the battery is set
  Resting,        // in the nest, charged, waiting to leave (Labella's leave probability)
  Retired,        // in the nest for good (Null endgame, Ill retirement, stop rules)
  Lost,           // battery reached 0: an obstacle for good
};
inline constexpr int kNumStates = 7;

inline const char* state_name(RobotState s) {
  switch (s) {
    case RobotState::Searching: return "searching";
    case RobotState::Collecting: return "collecting";
    case RobotState::Retreating: return "retreating";
    case RobotState::Charging: return "charging";
    case RobotState::Resting: return "resting";
    case RobotState::Retired: return "retired";
    case RobotState::Lost: return "lost";
  }
  return "?";
}

// Battery energy is an integer count of nano-batteries, so that energy put in, used and left
// add up exactly (E_d + E_b == E_in with no rounding), whatever the run length.
using Energy = int64_t;
inline constexpr Energy kFullBattery = 1'000'000'000;
inline Energy to_energy(double fraction) { return std::llround(fraction * double(kFullBattery)); }
inline double to_fraction(Energy e) { return double(e) / double(kFullBattery); }

}  // namespace battswarm
