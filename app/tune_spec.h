// A tune file: a base run config, the keys a derivative-free search may move (each with a range
// and a start), the objective (a measure's mean, or its ratio of means over a reference method,
// at one swarm size), the search seeds (the same for every evaluation: common random numbers),
// disjoint validation seeds, the NLopt algorithm and the evaluation budget. Loaded strictly like
// run configs and batches (sim/config_yaml.h): unknown keys and bad values are FILE:LINE:COL errors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/config.h"

namespace battswarm {

struct TuneKey {
  std::string key;        // a numeric run config key path, e.g. adaptive.w1
  bool integer = false;   // an integer key: the search's value is rounded
  double lo = 0, hi = 0;  // the search range, inclusive
  double start = 0;       // the first point (default: the base config's value)
};

enum class TuneStatistic { Ratio, Mean };

struct TuneSpec {
  std::string path;      // the tune file as given
  std::string text;      // its bytes as read
  std::string name;      // `name:` or the file stem
  RunConfig treatment;   // base + run:, with objective.method and swarm_size: the search keys go on it
  RunConfig reference;   // the same with objective.reference and reference_run: (ratio only)
  std::string measure;   // a summary measure (analysis/data.h measure_names), e.g. eta_prime
  TuneStatistic statistic = TuneStatistic::Ratio;
  std::vector<TuneKey> keys;
  std::vector<uint64_t> search_seeds;      // every evaluation runs these
  std::vector<uint64_t> validation_seeds;  // disjoint from search_seeds
  // an NLopt derivative-free algorithm; default LN_BOBYQA (bounded quadratic models: the fewest
  // evaluations per step of a smooth-ish objective), GN_DIRECT_L when one key is searched
  std::string algorithm = "LN_BOBYQA";
  int max_evaluations = 40;
};

// The NLopt algorithms a tune file may name: derivative-free and needing no subsidiary optimiser.
const std::vector<std::string>& tune_algorithms();

// Loads and validates a tune file (every key's range ends and start are checked on the treatment
// config); throws ConfigError "FILE:LINE:COL: key: what is wrong (got X, expected Y)".
TuneSpec load_tune(const std::string& path);

// The treatment's config at point x (one value per TuneKey; integer keys rounded), validated.
RunConfig tune_point_config(const TuneSpec& spec, const std::vector<double>& x);

// The value of key k at x as recorded and run: integers rounded, others at 6 significant digits,
// so that the point written down is the point simulated.
double tune_value(const TuneKey& k, double x);

}  // namespace battswarm
