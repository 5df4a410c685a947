// Declared analyses: a batch file's `analysis:` section (or a file given to `report --analysis`)
// names comparisons, equivalences and factor effects, judged on the batch's runs. The paper's
// four claims are one such declaration (configs/analyses/paper_claims.yaml, built in).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "analysis/compare.h"
#include "analysis/data.h"

namespace battswarm::analysis {

// A place in a declaration, for messages: "FILE:LINE:COL".
struct DeclPos {
  std::string file;
  int line = 1, col = 1;
  std::string text() const { return file + ":" + std::to_string(line) + ":" + std::to_string(col); }
};

// One side of a comparison: key -> values. A key with several values makes one comparison per
// value; the other side's list of the same length is zipped with it, a single value repeats.
// `best_of` (factor effects only): at each level, the value whose point has the highest mean.
struct SideKey {
  std::string key;
  std::vector<std::string> values;
  bool best_of = false;
  DeclPos pos;
};
using Side = std::vector<SideKey>;

enum class Holds { All, Most, Any };
enum class Decider { Welch, MannWhitney, Wilcoxon };

// Where the comparisons are made: at each level of the `over` keys (default: every swept key the
// sides do not name, less `pool`), pooled over the `pool` keys; any other swept key splits the
// family into one verdict per level.
struct Placement {
  std::vector<std::string> over;
  bool over_given = false;
  std::vector<std::string> pool;
  DeclPos pos;
};

struct ComparisonDecl {
  std::string name, statement;
  int claim = 0;                 // the paper's claim number (paper_claims.yaml), 0 otherwise
  Side treatment, reference;
  Placement where;
  std::string measure = "eta_prime";
  Decider test = Decider::Welch;
  bool greater = true;           // what the treatment is expected to be
  double ratio = 1;              // tested against ratio x the reference
  std::string unit;              // "" (each comparison counts) or a key: a level counts, for when all its comparisons are
  Holds holds = Holds::All;
  std::string label;             // "{treatment.method} at {swarm.size}"; "" for the default
  std::vector<std::string> needs;  // method names the verdict needs, in message order ("" = from the sides)
  DeclPos pos;
};

struct EquivalenceDecl {
  std::string name, statement;
  Side treatment, reference;
  Placement where;
  std::string measure = "eta_prime";
  double margin = 0.05;
  bool relative = true;          // margin as a share of the reference mean (else in the measure's units)
  std::string label;
  DeclPos pos;
};

struct FactorEffectDecl {
  std::string name, statement;
  int claim = 0;
  Side treatment, reference;
  std::string factor;            // the swept key whose levels the gain is followed over
  DeclPos factor_pos;
  Placement where;               // pool/over of the remaining keys (over: split by default)
  std::string measure = "eta_prime";
  bool ratio = true;             // gain = mean ratio (else the difference of means)
  bool has_within = false;       // the gain expected inside [within_low, within_high] at every level
  double within_low = 0, within_high = 0;
  int trend = 0;                 // expected trend: -1 decreasing, +1 increasing, 0 none stated
  std::string scale = "linear";  // x of the trend: linear (the level's value), log2, or index
  std::vector<std::string> needs;
  DeclPos pos;
};

struct Declaration {
  std::string source;            // the file it came from
  std::vector<std::string> includes;  // shipped analyses it includes (paper_claims)
  std::vector<ComparisonDecl> comparisons;
  std::vector<EquivalenceDecl> equivalences;
  std::vector<FactorEffectDecl> factor_effects;
  std::vector<std::string> also_measures;  // every entry judged again on these (verdicts only)
  int stability_resamples = 200;
  bool empty() const { return includes.empty() && comparisons.empty() && equivalences.empty() && factor_effects.empty(); }
};

// Parses an analysis mapping (a batch file's `analysis:` node, or a whole --analysis file);
// `prefix` names the node in messages ("analysis."). Throws InputError
// "FILE:LINE:COL: key.path: what is wrong (got X, expected Y)". Shipped analyses named under
// `include:` are parsed too (their entries appended), so a declaration is whole after this.
Declaration parse_declaration(const YAML::Node& node, const std::string& source, const std::string& prefix);
// The same with the text the node was parsed from, so that a plain `null` keeps its spelling
// (`method: null` names the null-informed method) and messages can quote it.
Declaration parse_declaration_text(const YAML::Node& node, const std::string& source, const std::string& prefix,
                                   const std::string& text);
// A whole file (at most 1 MiB): its top level is the analysis mapping, or holds `analysis:`.
Declaration load_declaration_file(const std::string& path);
// The keys a declaration (an `analysis:` section) holds, for `battswarm show --schema`.
const std::vector<std::string>& declaration_keys();
// DIR/batch.yaml's `analysis:` section when it has one; an empty declaration otherwise.
Declaration batch_declaration(const std::string& dir);

// The shipped analyses: name -> YAML text (configs/analyses/NAME.yaml, compiled in).
const std::vector<std::pair<std::string, std::string>>& shipped_analyses();
// The paper's claims as a declaration (configs/analyses/paper_claims.yaml).
const Declaration& paper_claims_declaration();

// Checks every key a declaration names against the batch's swept keys and every value against
// their levels; throws InputError at the declaration's place.
void check_declaration(const Declaration& d, const BatchData& batch);

// Keys as the analysis names them: "method", "swarm.size" (also "swarm_size"), the extra keys.
std::vector<std::string> point_keys(const BatchData& batch);

// ---- evaluation ----

enum class Verdict { Holds, DoesNotHold, CannotJudge };
const char* verdict_name(Verdict v);  // "holds", "does not hold", "cannot be judged"

// One verdict of an entry: for one combination of the keys that split it ("" when none).
struct Judgement {
  std::string entry;             // the entry's name
  int claim = 0;
  std::string statement;
  std::string split;             // "energy.w3=0.01" or ""
  std::string kind;              // "comparison", "equivalence", "factor effect"
  std::string verdict;           // holds / does not hold / cannot be judged; equivalent / different / not determined; changes / ...
  Verdict claim_verdict = Verdict::CannotJudge;  // comparisons and gain ranges
  std::string reason;            // one line
  std::string evidence;          // Markdown table(s)
  std::vector<Comparison> comparisons;
  Tally counts;
  std::vector<std::string> untestable;
  double stability = -1;         // share of seed resamples with the same verdict; -1 not computed
  int stability_resamples = 0;
};

// The options of one evaluation: the seed bootstrap's count (0: none) and the measure to judge on
// ("" = each entry's own).
struct EvalOptions {
  int stability_resamples = 0;
  std::string measure;
  bool with_ci = true;           // the ratio's BCa CIs (a seed resample only needs the verdict)
};

std::vector<Judgement> evaluate(const Declaration& d, const BatchData& batch, const std::vector<Group>& groups,
                                const EvalOptions& o);

// "0.97 of 200 (stable)" / "0.64 of 200: fragile" / "–"
std::string stability_text(const Judgement& j);
// flips in more than 1 resample in 5
inline bool fragile(double stability) { return stability >= 0 && stability < 0.8; }
inline bool fragile(const Judgement& j) { return fragile(j.stability); }
// ", stability 0.97", ", fragile (0.64)", or "" when not computed (the study's claim cells)
std::string stability_clause(double stability);

// The seed bootstrap: `resamples` draws of the batch's seeds with replacement (splitmix64 from
// the fixed seed kStabilitySeed), each giving the groups made of the drawn seeds' runs (a seed
// drawn twice enters twice, its runs paired by the draw).
inline constexpr uint64_t kStabilitySeed = 20261217;
std::vector<std::vector<size_t>> seed_resamples(size_t seeds, int resamples, uint64_t seed = kStabilitySeed);
std::vector<Group> resample_groups(const std::vector<Group>& groups, const std::vector<long long>& seeds,
                                   const std::vector<size_t>& draw);
std::vector<long long> batch_seeds(const std::vector<Group>& groups);

// ---- the statistics of the new entries ----

// TOST with Welch's tests: treatment a against reference b within a margin. Relative: the ratio
// of means inside [1 - m, 1 + m] (tests of a - (1 -/+ m) b); absolute: the difference inside
// [-m, m]. Equivalent when both one-sided p < kAlpha; different when a reversed one-sided test
// (the mean beyond a margin) gives p < kAlpha; otherwise not determined. The deciding interval:
// the 90% Welch CI of the difference (absolute), or the 90% BCa CI of the ratio (relative).
struct Tost {
  double p_low = 0, p_high = 0, p = 0;       // H1: above the lower margin; below the upper; max of both
  double p_beyond_low = 0, p_beyond_high = 0;  // H1: below the lower margin; above the upper
  double estimate = 0;                       // difference or ratio of means
  Interval ci90;
  std::string verdict;                       // equivalent | different | not determined
};
Tost tost(const std::vector<double>& a, const std::vector<double>& b, double margin, bool relative,
          bool with_ci = true);
// One-sided Welch p for H1: mean(a) > mean(b) (greater) or < (less); NaN when undefined. Two
// samples of at least 2 values with no spread on either side give 0 when their means lie that way, else 1.
double welch_one_sided(const std::vector<double>& a, const std::vector<double>& b, bool greater);
// The (1 - 2 alpha) Welch CI of mean(a) - mean(b), alpha = 0.05 gives the 90% CI.
Interval welch_diff_ci(const std::vector<double>& a, const std::vector<double>& b, double level);

// The interaction F test of a two-way model y ~ side * level (side: treatment/reference, level:
// the factor's L levels), by least squares of the full (2L cell means) model against the additive
// one (1 + (L - 1) + 1 parameters): F = ((RSS_add - RSS_full) / (L - 1)) / (RSS_full / (N - 2L)).
// y is log(measure) for a ratio gain (the gain's change is then the interaction), the measure
// itself for a difference. cells[side][level] are the values; NaN p when undefined.
struct Interaction {
  double f = 0, p = 0;
  int df1 = 0, df2 = 0;
};
Interaction interaction_test(const std::vector<std::vector<std::vector<double>>>& cells);
// P(F > f) for F(d1, d2).
double f_sf(double f, double d1, double d2);

}  // namespace battswarm::analysis
