// Synthetic but realistic recorded files for the analysis tests, written into a temp folder.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/csv.h"

namespace battswarm::analysis::testing {

namespace fs = std::filesystem;

// A fresh empty folder under the system temp dir, named after the running test.
inline std::string temp_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p = fs::temp_directory_path() /
                     ("battswarm_analysis_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline const char* kSummaryHeader =
    "method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,"
    "energy_in,eta,eta_prime,robots_lost,robots_retired,rounds";

// deterministic noise in [-1, 1] from integers
inline double noise(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E5ull);
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 29;
  return double(x % 2000001) / 1000000.0 - 1.0;
}

// one summary row whose numbers agree with each other: eta' = r / (used + left), eta = r / t
inline std::string summary_row(const std::string& method, int size, int seed, double eta_prime, double r) {
  const double energy_in = r / eta_prime, used = energy_in * 0.8, left = energy_in - used;
  const double t = 2000 + 40.0 * size;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s,%d,%d,%d,%.6g,%s,%.6g,%.17g,%.17g,%.17g,%.6g,%.17g,%d,%d,%d", method.c_str(),
                size, seed, int(t * 5), t, r >= 125 ? "all_collected" : "endgame", r, used, left, energy_in, r / t,
                r / (used + left), 0, size / 4, size * 3);
  return buf;
}

struct BatchSpec {
  std::vector<std::string> methods;
  std::vector<int> sizes;
  int seeds = 5;
  // mean eta' of a method at a size
  std::function<double(const std::string&, int)> eta_prime;
  std::vector<int> failed;        // indexes of runs written as failed
  std::vector<int> left_out;      // indexes of runs in manifest.csv only (missing)
  bool manifest = true;
};

// Writes DIR/runs.csv and DIR/manifest.csv as `battswarm batch` does: runs.csv is
// run_id,status,method,swarm.size,<summary columns but method, which the swept key holds>.
inline void write_batch(const std::string& dir, const BatchSpec& spec) {
  std::string runs = std::string("run_id,status,method,swarm.size,") + (kSummaryHeader + 7) + "\n";
  std::string manifest = "run_id,method,swarm.size,seed\n";
  int index = 0;
  for (const auto& m : spec.methods)
    for (int s : spec.sizes)
      for (int seed = 1; seed <= spec.seeds; ++seed, ++index) {
        char id[64];
        std::snprintf(id, sizeof id, "r%04d", index);
        manifest += std::string(id) + "," + m + "," + std::to_string(s) + "," + std::to_string(seed) + "\n";
        if (std::find(spec.left_out.begin(), spec.left_out.end(), index) != spec.left_out.end()) continue;
        const std::string keys = std::string(id) + ",%s," + m + "," + std::to_string(s) + ",";
        char head[256];
        if (std::find(spec.failed.begin(), spec.failed.end(), index) != spec.failed.end()) {
          std::snprintf(head, sizeof head, keys.c_str(), "failed");
          runs += std::string(head) + ",,,,,,,,,,,,," + "\n";  // 14 empty summary cells
          continue;
        }
        std::snprintf(head, sizeof head, keys.c_str(), "ok");
        const double ep = spec.eta_prime(m, s) * (1 + 0.1 * noise(uint64_t(index), 1));
        const double r = std::min(125.0, 60 + 8 * std::log2(double(s)) + 10 * noise(uint64_t(index), 2));
        const std::string summary = summary_row(m, s, seed, ep, std::round(r));
        runs += head + summary.substr(summary.find(',') + 1) + "\n";
      }
  write_file(dir + "/runs.csv", runs);
  if (spec.manifest) write_file(dir + "/manifest.csv", manifest);
}

// The paper's picture: null > ill > well > baseline, a gain that shrinks from ~3.3x to ~2.3x;
// the +null variants of Labella and Liu beat the plain ones.
inline double paper_like(const std::string& m, int s) {
  const double l = std::log2(double(s));
  const double base = 0.5 + 0.02 * l;
  if (m == "baseline") return base;
  if (m == "null") return base * (3.5 - 0.15 * l);
  if (m == "ill") return base * (3.0 - 0.12 * l);
  if (m == "well") return base * (2.6 - 0.05 * l);
  if (m == "labella") return 0.9 * base;
  if (m == "liu") return 1.1 * base;
  if (m == "labella+null") return 2.0 * base;
  if (m == "liu+null") return 2.2 * base;
  return base;
}

inline const std::vector<std::string> kAllMethods = {"baseline", "well", "ill", "null",
                                                     "labella", "liu", "labella+null", "liu+null"};
inline const std::vector<int> kPaperSizes = {2, 4, 8, 16, 32, 64, 128, 256};

// A run folder: summary.csv, timeseries.csv (1 row/s), rounds.csv, robots.csv for `robots`
// robots of which `rounds` rounds each; states move from searching to retired over time.
inline void write_run(const std::string& dir, int robots, int rounds, int seconds = 600) {
  write_file(dir + "/summary.csv", std::string(kSummaryHeader) + "\n" + summary_row("null", robots, 7, 1.5, 90) + "\n");
  std::string ts =
      "tick,time_s,searching,collecting,retreating,charging,resting,retired,lost,resources_collected,"
      "energy_in,energy_used,energy_left\n";
  for (int t = 0; t <= seconds; ++t) {
    const int retired = robots * t / (seconds + 1);
    const int charging = (robots - retired) / 4, retreating = (robots - retired) / 4;
    const int searching = robots - retired - charging - retreating;
    const double in = robots * (1 + 0.002 * t), used = robots * 0.0012 * t;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%d,%d,0,%d,%d,0,%d,0,%d,%.17g,%.17g,%.17g\n", t * 5, t, searching, retreating,
                  charging, retired, 90 * t / seconds, in, used, in - used);
    ts += buf;
  }
  write_file(dir + "/timeseries.csv", ts);
  std::string rd = "robot,round,t_leave_s,t_return_s,f,v,dE,EL_before,C_before,EL_after,C_after,EU_after,eee,nest_delay_s\n";
  for (int r = 0; r < robots; ++r) {
    double el = 0.3, c = 0.5;
    for (int k = 0; k < rounds; ++k) {
      const double leave = 5 + k * 120 + r, ret = leave + 90;
      const double el2 = std::min(0.9, el + 0.02 * (1 + r % 3)), c2 = std::max(0.05, c - 0.01);
      char buf[256];
      std::snprintf(buf, sizeof buf, "%d,%d,%g,%g,%d,%d,%g,%g,%g,%g,%g,%g,0,20\n", r, k + 1, leave, ret, k % 2, r % 4,
                    0.3, el, c, el2, c2, el2 + c2);
      rd += buf;
      el = el2;
      c = c2;
    }
  }
  write_file(dir + "/rounds.csv", rd);
  std::string rb = "robot,state,x,y,yaw,battery,EL,C,EU,eee,rounds,resources,energy_in,energy_used,energy_left\n";
  for (int r = 0; r < robots; ++r) rb += std::to_string(r) + ",retired,2,3,0,0.5,0.4,0.4,0.8,0,3,2,2,1.5,0.5\n";
  write_file(dir + "/robots.csv", rb);
}

}  // namespace battswarm::analysis::testing

namespace battswarm::analysis::testing {
// the InputError message of f(), or "" if it did not throw
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline int count_of(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}
}  // namespace battswarm::analysis::testing
