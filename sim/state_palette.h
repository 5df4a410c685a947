// The one palette of battswarm: the colour of every robot state, used by the video's LEDs and
// legend, the figures' `states` plot and the browser viewer. Okabe-Ito (Okabe & Ito 2008), the
// colour-blind-safe set the figures already use; a robot state's colour is defined here only.
// (Lives beside robot_state.h so that sim, render and analysis read it without depending on each
// other; it holds numbers only.)
#pragma once

#include <array>
#include <cstdint>

#include "sim/robot_state.h"

namespace battswarm {

struct Srgb8 {
  uint8_t r = 0, g = 0, b = 0;
};

namespace okabe_ito_srgb {
inline constexpr Srgb8 kBlack{0x00, 0x00, 0x00};
inline constexpr Srgb8 kOrange{0xE6, 0x9F, 0x00};
inline constexpr Srgb8 kSkyBlue{0x56, 0xB4, 0xE9};
inline constexpr Srgb8 kGreen{0x00, 0x9E, 0x73};
inline constexpr Srgb8 kYellow{0xF0, 0xE4, 0x42};
inline constexpr Srgb8 kBlue{0x00, 0x72, 0xB2};
inline constexpr Srgb8 kVermillion{0xD5, 0x5E, 0x00};
inline constexpr Srgb8 kPurple{0xCC, 0x79, 0xA7};
}  // namespace okabe_ito_srgb

// Indexed by RobotState.
inline constexpr std::array<Srgb8, kNumStates> kStateColors = {
    okabe_ito_srgb::kSkyBlue,    // searching
    okabe_ito_srgb::kYellow,     // collecting
    okabe_ito_srgb::kVermillion, // retreating
    okabe_ito_srgb::kOrange,     // charging
    okabe_ito_srgb::kGreen,      // resting
    okabe_ito_srgb::kPurple,     // retired
    okabe_ito_srgb::kBlack,      // lost
};

constexpr Srgb8 state_color(RobotState s) { return kStateColors[static_cast<int>(s)]; }

}  // namespace battswarm
