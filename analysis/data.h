// Loading a batch's runs.csv (and manifest.csv) and grouping its runs into per-point statistics.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/csv.h"
#include "analysis/stats.h"

namespace battswarm::analysis {

// summary.csv's columns, in the order docs/formats.md gives them.
const std::vector<std::string>& summary_columns();
// The summary columns that older batches lack (energy_start .. eta_prime_equal_work, appended
// after rounds); such batches still load and their measures read "not recorded".
const std::vector<std::string>& added_summary_columns();
// The summary columns as runs.csv may carry them: today's, then each older file's (newest first).
const std::vector<std::vector<std::string>>& summary_column_readings();
// The equal-work columns: all three are empty in a run that never collected the count.
const std::vector<std::string>& equal_work_columns();
// The measures aggregated per point: eta_prime, eta, resources_collected, then the energy
// terms (energy_in, energy_start, energy_charged, energy_used, energy_left), energy_per_resource
// (energy_used / r, a run's own ratio), the equal-work ones, ticks, sim_seconds,
// resources_existed, completion (r / resources_existed; for a file without that column, 1 for a
// run whose stop_reason is all_collected, else absent), robots_lost, robots_retired and rounds;
// then the measures that leave the starting charge out: eta_charged (r / energy_charged), eta_used
// (r / energy_used) and eta_charged_equal_work (the equal-work count / the energy charged up to it),
// each a run's own ratio, absent where its denominator is 0 or its columns were not recorded.
const std::vector<std::string>& measure_names();
// Methods in the paper's order (for sorting tables and legends); unknown methods sort after.
int method_rank(const std::string& method);

// One run of a batch as runs.csv (or, for a missing run, manifest.csv) records it.
struct RunRow {
  std::string run_id;
  std::string status;              // ok | failed | missing (so in runs.csv, or in manifest.csv only)
  std::string method;              // from the summary; for failed/missing runs from a swept key
  long long swarm_size = 0;        // robots; 0 when a failed run's size is unknown
  long long seed = -1;             // the run's seed (its summary, a uint64's bits); -1 for failed/missing runs
  std::vector<std::string> extra;  // values of BatchData::extra_keys
  // measure_names() -> value, ok runs only; a measure the run lacks (not recorded, or an
  // equal-work count never reached, or energy per resource with r = 0) is absent
  std::map<std::string, double> values;
};

struct BatchData {
  std::string dir;
  std::vector<std::string> header;      // runs.csv's header, for schema checks
  std::vector<std::string> swept_keys;  // runs.csv columns between status and the summary
  std::vector<std::string> extra_keys;  // swept keys that group points besides method and size
  std::vector<RunRow> runs;             // runs.csv rows, then missing manifest runs
  int manifest_runs = -1;               // rows of manifest.csv, -1 without one
  // manifest.csv's rows as (swept key -> value), for the factor levels of every run planned
  std::vector<std::map<std::string, std::string>> manifest;
  bool has_added_columns = false;       // runs.csv carries added_summary_columns()
  bool has_resources_existed = false;   // runs.csv carries resources_existed (and so `completion`)
};

// Reads DIR/runs.csv (and DIR/manifest.csv when present). Throws InputError on a malformed file,
// a header that is not `run_id,status,<swept keys>,<summary columns>`, a status other than
// ok/failed/missing, a
// duplicated run_id, or a manifest whose swept keys differ from runs.csv's.
BatchData load_batch(const std::string& dir);

// Concatenates batches (e.g. shards read separately); throws InputError naming both files when
// their runs.csv headers differ, and on a run_id present in both.
BatchData merge_batches(const std::vector<BatchData>& parts);

struct GroupKey {
  std::string method;
  long long swarm_size = 0;
  std::vector<std::string> extra;
  bool operator<(const GroupKey& o) const;
  bool operator==(const GroupKey& o) const = default;
};

// One measure's values over a point's ok runs that have it, with each value's seed (for pairing).
struct Sample {
  std::vector<double> values;
  std::vector<long long> seeds;
};

// One point of the sweep: its ok runs' statistics and the runs that are not there.
struct Group {
  GroupKey key;
  int n_ok = 0, n_failed = 0, n_missing = 0;
  std::map<std::string, Stats> stats;     // measure_names() -> statistics over the ok runs
  std::map<std::string, Sample> samples;  // measure_names() -> the values behind stats
};

// Groups the runs by (method, swarm size, extra keys), sorted by method rank, size, extras.
// Failed and missing runs are counted in their group and never enter the statistics.
std::vector<Group> aggregate(const BatchData& batch);

// "w3=0.01, tau=20" for a key's extras, "" when there are none.
std::string extras_label(const std::vector<std::string>& keys, const std::vector<std::string>& values);

}  // namespace battswarm::analysis
