// The swept dimensions of a batch besides method and swarm size (the "other swept keys"): each
// is one key, or a zip group of keys that vary together, found from manifest.csv's rows.
#pragma once

#include <string>
#include <vector>

#include "analysis/data.h"

namespace battswarm::analysis {

inline constexpr const char* kFidelityKey = "swarm.fidelity";

struct Factor {
  std::vector<std::string> keys;     // in sweep order; the first key's value is the level
  std::vector<size_t> columns;       // each key's index in BatchData::extra_keys (and GroupKey::extra)
  std::vector<std::string> levels;   // the first key's values: ascending when all are numbers, else in sweep order
  bool numeric = false;
  // "energy.p", or for a zip "energy.alpha_s (zip: energy.alpha_s, energy.alpha_r)"
  std::string name() const;
  // a point's level (its first key's value) and where it sits in `levels` (-1 if absent)
  const std::string& level_of(const std::vector<std::string>& extra) const { return extra[columns[0]]; }
  int level_index(const std::vector<std::string>& extra) const;
};

// The batch's factors, in sweep order. Two varying keys are one zip group when their values pair
// one to one over every planned run (manifest.csv, or runs.csv without one); keys that take a
// single value are not factors.
std::vector<Factor> batch_factors(const BatchData& batch);

// "energy.p; energy.alpha_s (zip: ...)": the factors' names, for messages.
std::string factor_names(const std::vector<Factor>& factors);

}  // namespace battswarm::analysis
