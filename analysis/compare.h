// Comparisons of two points of a batch on one measure, as the claims, the sensitivity figure, the
// study report and the fidelity section make them: the ratio of means with its BCa 95% CI, Welch,
// Mann-Whitney U and (paired by seed) Wilcoxon p-values, and a family's Holm correction.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/bootstrap.h"
#include "analysis/data.h"
#include "analysis/stats.h"

namespace battswarm::analysis {

inline constexpr double kAlpha = 0.05;  // significance level, after Holm's correction

// Where a comparison falls: significantly in the direction a claim says, not detectably
// different, or significantly the other way.
enum class Direction { For, None, Against };
const char* direction_name(Direction d);  // "for", "no difference", "against"

// challenger a against reference b on `measure`, testing mean(a) = factor * mean(b): the tests
// run on a's values against b's values times factor (Wilcoxon on the pairs a_i - factor b_i of
// runs with the same seed); the ratio and its CI are mean(a) / mean(b), factor aside.
struct Comparison {
  std::string label;           // "null at 16": what the report lists
  std::string measure;
  double factor = 1;
  bool claim_greater = true;   // the claim says mean(a) > factor mean(b) (false: below)
  Stats a, b;                  // the two samples' statistics
  double ratio = 0;            // mean(a) / mean(b)
  Interval ratio_ci;           // BCa, kBootstrapResamples resamples, seeded by the values
  int pairs = 0;               // seeds present in both points
  TestResult welch, mwu, wilcoxon;
  // Holm-adjusted p-values within the comparison's family (one adjustment per test)
  double p_holm = 0, p_holm_mwu = 0, p_holm_wilcoxon = 0;
  Direction direction = Direction::None;  // the verdict: Holm-corrected Welch at kAlpha
  Direction direction_mwu = Direction::None, direction_wilcoxon = Direction::None;
  // a secondary test (Holm-corrected) classifies differently from Welch
  bool tests_disagree() const;
};

// with_ci = false leaves the ratio's CI undefined (a seed resample needs only the verdict).
Comparison compare(const Group& a, const Group& b, const std::string& measure, const std::string& label,
                   double factor = 1, bool claim_greater = true, bool with_ci = true);

// Holm-corrects each test across `family` and sets the directions (alone: a family of one).
void correct_family(std::vector<Comparison>& family);

// A family's comparisons counted in the three groups, with the labels of each group.
struct Tally {
  int n_for = 0, n_none = 0, n_against = 0, n_disagree = 0;
  std::string for_list, none_list, against_list, disagree_list;  // "null at 2, well at 4"
  int total() const { return n_for + n_none + n_against; }
  void add(Direction d, const std::string& label);
  // "16 comparisons: 12 significantly for, 4 not detectably different (labella at 2, ...), 0
  // significantly against"; `what` names the counted things
  std::string text(const std::string& what = "comparisons") const;
};
Tally tally(const std::vector<Comparison>& family);

// method -> size -> point, over points with ok runs
using PointTable = std::map<std::string, std::map<long long, const Group*>>;
PointTable point_table(const std::vector<Group>& groups);
const Group* find_point(const PointTable& t, const std::string& method, long long size);

// Markdown pieces shared by the report's tables: "%.4g" or "–" for NaN; "1.23 [1.1, 1.4]".
std::string f4(double v);
std::string p_text(double p);  // "0.0123", "3.2e-07", "–"
std::string mean_ci(const Stats& s);
std::string ratio_ci_text(const Comparison& c);

}  // namespace battswarm::analysis
