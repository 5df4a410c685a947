// Synthetic but realistic recorded files for the analysis tests, written into a temp folder.
#pragma once

#include <algorithm>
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

inline const char* kLegacySummaryHeader =
    "method,swarm_size,seed,ticks,sim_seconds,stop_reason,resources_collected,energy_used,energy_left,"
    "energy_in,eta,eta_prime,robots_lost,robots_retired,rounds";
inline const std::string kSummaryHeader = std::string(kLegacySummaryHeader) +
    ",energy_start,energy_charged,equal_work_seconds,equal_work_energy_in,eta_prime_equal_work";

// the empty summary cells of a failed or missing row (`n` summary columns), with their commas
inline std::string empty_cells(int n) { return std::string(size_t(n), ','); }

// deterministic noise, uniform in [-1, 1), from integers (the splitmix64 finalizer of a and b)
inline double noise(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ull + b * 0xC2B2AE3D27D4EB4Full + 0x632BE59BD9B4E5ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  x ^= x >> 31;
  return double(x >> 11) * 0x1.0p-52 - 1.0;
}

// The starting charge of a robot (battery): 0.8 for the adaptive methods, 1 for the others.
inline double start_charge(const std::string& method) {
  return method == "baseline" || method == "labella" || method == "liu" || method == "random_walk" ? 1.0 : 0.8;
}

// one summary row whose numbers agree with each other: eta' = r / (used + left), eta = r / t,
// energy_in = energy_start + energy_charged, and the equal-work view when r reaches 100 (empty
// cells otherwise); `legacy` leaves the five added columns out, as older batches wrote it
inline std::string summary_row(const std::string& method, int size, int seed, double eta_prime, double r,
                               bool legacy = false) {
  const double energy_in = r / eta_prime, used = energy_in * 0.8, left = energy_in - used;
  const double t = 2000 + 40.0 * size;
  char buf[768];
  std::snprintf(buf, sizeof buf, "%s,%d,%d,%d,%.6g,%s,%.6g,%.17g,%.17g,%.17g,%.6g,%.17g,%d,%d,%d", method.c_str(),
                size, seed, int(t * 5), t, r >= 125 ? "all_collected" : "endgame", r, used, left, energy_in, r / t,
                r / (used + left), 0, size / 4, size * 3);
  std::string row = buf;
  if (legacy) return row;
  const double start = std::min(size * start_charge(method), 0.9 * energy_in), charged = energy_in - start;
  if (r >= 100) {
    // the first 100 resources took 75% of the time and a share of the energy put in
    const double ew_energy = start + charged * 0.7 * 100 / r;
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.6g,%.17g,%.17g", start, charged, 0.75 * t, ew_energy,
                  100 / ew_energy);
  } else {
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g,,,", start, charged);
  }
  return row + buf;
}

// One dimension of a synthetic sweep besides method and size: a key, or a zip of keys that vary
// together; each level holds one value per key.
struct Dimension {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> levels;
};

struct BatchSpec {
  std::vector<std::string> methods;
  std::vector<int> sizes;
  int seeds = 5;
  // mean eta' of a method at a size (or, when set, eta_prime_at with the point's extra values)
  std::function<double(const std::string&, int)> eta_prime;
  std::function<double(const std::string&, int, const std::vector<std::string>&)> eta_prime_at;
  // mean resources collected; default: 60 + 8 log2(size), at most 125
  std::function<double(const std::string&, int, const std::vector<std::string>&)> resources;
  std::vector<Dimension> dims;    // other swept keys, after method and swarm.size
  double spread = 0.1;            // relative noise of eta' per run
  double seed_shared = 0;         // the part of that noise common to all methods of a seed
  std::vector<int> failed;        // indexes of runs written as failed
  std::vector<int> left_out;      // indexes of runs in manifest.csv only (missing)
  bool manifest = true;
  bool legacy = false;            // write runs.csv without the five added summary columns
};

// Writes DIR/runs.csv and DIR/manifest.csv as `battswarm batch` does: runs.csv is
// run_id,status,method,swarm.size,<dims' keys>,<summary columns but method, which the swept key
// holds>; manifest order is method, size, dims (first outermost), seeds innermost.
inline void write_batch(const std::string& dir, const BatchSpec& spec) {
  const std::string summary_header = spec.legacy ? std::string(kLegacySummaryHeader) : kSummaryHeader;
  const int summary_cells = int(std::count(summary_header.begin(), summary_header.end(), ',')) + 1;
  std::string keys_header = "method,swarm.size";
  for (const auto& d : spec.dims)
    for (const auto& k : d.keys) keys_header += "," + k;
  std::string runs = "run_id,status," + keys_header + "," + summary_header.substr(7) + "\n";
  std::string manifest = "run_id," + keys_header + ",seed\n";
  // every combination of the dims' levels, first dim outermost
  std::vector<std::vector<std::string>> combos = {{}};
  for (const auto& d : spec.dims) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& level : d.levels) {
        auto e = c;
        e.insert(e.end(), level.begin(), level.end());
        next.push_back(e);
      }
    combos = next;
  }
  int index = 0;
  for (const auto& m : spec.methods)
    for (int s : spec.sizes)
      for (const auto& extra : combos)
        for (int seed = 1; seed <= spec.seeds; ++seed, ++index) {
          char id[64];
          std::snprintf(id, sizeof id, "r%04d", index);
          std::string keys = m + "," + std::to_string(s);
          for (const auto& v : extra) keys += "," + v;
          manifest += std::string(id) + "," + keys + "," + std::to_string(seed) + "\n";
          if (std::find(spec.left_out.begin(), spec.left_out.end(), index) != spec.left_out.end()) continue;
          if (std::find(spec.failed.begin(), spec.failed.end(), index) != spec.failed.end()) {
            runs += std::string(id) + ",failed," + keys + empty_cells(summary_cells - 1) + "\n";
            continue;
          }
          const double mean = spec.eta_prime_at ? spec.eta_prime_at(m, s, extra) : spec.eta_prime(m, s);
          const double wobble = (1 - spec.seed_shared) * noise(uint64_t(index), 1) +
                                spec.seed_shared * noise(uint64_t(seed), 3);
          const double ep = mean * (1 + spec.spread * wobble);
          const double r_mean =
              spec.resources ? spec.resources(m, s, extra) : 60 + 8 * std::log2(double(s));
          const double r = std::min(125.0, r_mean + 10 * noise(uint64_t(index), 2));
          const std::string summary = summary_row(m, s, seed, ep, std::round(r), spec.legacy);
          runs += std::string(id) + ",ok," + keys + summary.substr(summary.find(',')) + "\n";
        }
  write_file(dir + "/runs.csv", runs);
  if (spec.manifest) write_file(dir + "/manifest.csv", manifest);
}

// The paper's picture: null > ill > well > baseline, a gain that shrinks from 2.84x to 2.42x;
// the +null variants of Labella and Liu beat the plain ones.
inline double paper_like(const std::string& m, int s) {
  const double l = std::log2(double(s));
  const double base = 0.5 + 0.02 * l;
  if (m == "baseline") return base;
  if (m == "null") return base * (2.9 - 0.06 * l);
  if (m == "ill") return base * (2.4 - 0.05 * l);
  if (m == "well") return base * (2.0 - 0.02 * l);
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
  write_file(dir + "/summary.csv", kSummaryHeader + "\n" + summary_row("null", robots, 7, 1.5, 90) + "\n");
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
