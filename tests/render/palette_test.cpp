// The state palette (sim/state_palette.h) stays distinguishable for colour-blind viewers: every
// pair of state colours is simulated under deuteranopia, protanopia and tritanopia (Machado,
// Oliveira & Fernandes 2009, severity 1.0, applied in linear RGB) and must stay at least
// kMinDeltaE apart in CIEDE2000. The video's LEDs, its legend and the chart strip use it.
#include <array>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "render/scene.h"
#include "sim/state_palette.h"

namespace battswarm {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;
using Vec3 = std::array<double, 3>;

// Machado et al. 2009, Table 1, severity 1.0 (linear RGB -> simulated linear RGB)
const Mat3 kNormal = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const Mat3 kProtanopia = {{{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}}};
const Mat3 kDeuteranopia = {{{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}}};
const Mat3 kTritanopia = {{{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};

// CIEDE2000: ~1 is a just-noticeable difference, ~10 reads as another colour at a glance.
// Okabe-Ito's closest pair under these simulations is 10.9 (charging vs retired, tritanopia);
// the video's old colours had 8.2 (charging vs retired, deuteranopia).
constexpr double kMinDeltaE = 10.0;

double srgb_to_linear(uint8_t v) {
  const double c = v / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Vec3 simulate(const Mat3& m, Srgb8 c) {
  const Vec3 l = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
  Vec3 out{};
  for (int i = 0; i < 3; ++i) out[i] = std::clamp(m[i][0] * l[0] + m[i][1] * l[1] + m[i][2] * l[2], 0.0, 1.0);
  return out;
}

// linear sRGB -> CIE XYZ (D65) -> CIELAB
Vec3 lab(const Vec3& rgb) {
  const double X = 0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2];
  const double Y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double Z = 0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2];
  const auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(X / 0.95047), fy = f(Y / 1.0), fz = f(Z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// CIEDE2000 (Sharma, Wu & Dalal 2005), kL = kC = kH = 1
double delta_e2000(const Vec3& p, const Vec3& q) {
  const double C1 = std::hypot(p[1], p[2]), C2 = std::hypot(q[1], q[2]), Cb = 0.5 * (C1 + C2);
  const double G = 0.5 * (1 - std::sqrt(std::pow(Cb, 7) / (std::pow(Cb, 7) + std::pow(25.0, 7))));
  const double a1 = (1 + G) * p[1], a2 = (1 + G) * q[1];
  const double C1p = std::hypot(a1, p[2]), C2p = std::hypot(a2, q[2]);
  const auto hue = [](double b, double a) { return a == 0 && b == 0 ? 0.0 : std::fmod(deg(std::atan2(b, a)) + 360.0, 360.0); };
  const double h1 = hue(p[2], a1), h2 = hue(q[2], a2);
  const double dL = q[0] - p[0], dC = C2p - C1p;
  double dh = 0;
  if (C1p * C2p != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double dH = 2 * std::sqrt(C1p * C2p) * std::sin(rad(dh / 2));
  const double Lb = 0.5 * (p[0] + q[0]), Cbp = 0.5 * (C1p + C2p);
  double hb = h1 + h2;
  if (C1p * C2p != 0) {
    if (std::abs(h1 - h2) <= 180) hb = 0.5 * (h1 + h2);
    else hb = h1 + h2 < 360 ? 0.5 * (h1 + h2 + 360) : 0.5 * (h1 + h2 - 360);
  }
  const double T = 1 - 0.17 * std::cos(rad(hb - 30)) + 0.24 * std::cos(rad(2 * hb)) + 0.32 * std::cos(rad(3 * hb + 6)) -
                   0.20 * std::cos(rad(4 * hb - 63));
  const double dth = 30 * std::exp(-std::pow((hb - 275) / 25, 2));
  const double RC = 2 * std::sqrt(std::pow(Cbp, 7) / (std::pow(Cbp, 7) + std::pow(25.0, 7)));
  const double SL = 1 + 0.015 * (Lb - 50) * (Lb - 50) / std::sqrt(20 + (Lb - 50) * (Lb - 50));
  const double SC = 1 + 0.045 * Cbp, SH = 1 + 0.015 * Cbp * T, RT = -std::sin(rad(2 * dth)) * RC;
  return std::sqrt(std::pow(dL / SL, 2) + std::pow(dC / SC, 2) + std::pow(dH / SH, 2) + RT * (dC / SC) * (dH / SH));
}

double distance(const Mat3& vision, Srgb8 a, Srgb8 b) { return delta_e2000(lab(simulate(vision, a)), lab(simulate(vision, b))); }

TEST(Palette, LabOfKnownColours) {
  // checks the colour maths itself: white is L=100, pure sRGB red is (53.2, 80.1, 67.2)
  const Vec3 w = lab({1, 1, 1});
  EXPECT_NEAR(w[0], 100, 0.05);
  EXPECT_NEAR(w[1], 0, 0.05);
  EXPECT_NEAR(w[2], 0, 0.05);
  const Vec3 r = lab({1, 0, 0});
  EXPECT_NEAR(r[0], 53.24, 0.1);
  EXPECT_NEAR(r[1], 80.09, 0.2);
  EXPECT_NEAR(r[2], 67.20, 0.2);
  // Sharma et al.'s published CIEDE2000 test pairs 1 and 17
  EXPECT_NEAR(delta_e2000({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(delta_e2000({50, 2.5, 0}, {73, 25, -18}), 27.1492, 1e-4);
  // deuteranopia makes pure red and green hard to tell apart: far less than normal vision
  const Srgb8 red{255, 0, 0}, green{0, 160, 0};
  EXPECT_GT(distance(kNormal, red, green), 50);
  EXPECT_LT(distance(kDeuteranopia, red, green), 15);
}

TEST(Palette, StatesDistinctUnderColourBlindness) {
  const struct {
    const char* name;
    const Mat3* m;
  } kVisions[] = {{"normal", &kNormal}, {"protanopia", &kProtanopia}, {"deuteranopia", &kDeuteranopia}, {"tritanopia", &kTritanopia}};
  for (const auto& v : kVisions)
    for (int a = 0; a < kNumStates; ++a)
      for (int b = a + 1; b < kNumStates; ++b) {
        const double d = distance(*v.m, state_color(RobotState(a)), state_color(RobotState(b)));
        EXPECT_GE(d, kMinDeltaE) << v.name << ": " << state_name(RobotState(a)) << " vs " << state_name(RobotState(b));
      }
}

TEST(Palette, TheOldVideoColoursFailed) {
  // the video's colours before the one palette: retired violet looked like charging blue
  // under deuteranopia (issue 20); the test must be able to see that
  const Srgb8 old_charging{38, 102, 255}, old_retired{179, 77, 242};
  EXPECT_LT(distance(kDeuteranopia, old_charging, old_retired), kMinDeltaE);
}

TEST(Palette, VideoUsesThePalette) {
  for (int s = 0; s < kNumStates; ++s) {
    const Srgb8 c = state_color(RobotState(s));
    const Eigen::Vector4f led = led_color(RobotState(s));
    EXPECT_NEAR(led[0] * 255, c.r, 1e-3);
    EXPECT_NEAR(led[1] * 255, c.g, 1e-3);
    EXPECT_NEAR(led[2] * 255, c.b, 1e-3);
  }
}

}  // namespace
}  // namespace battswarm
