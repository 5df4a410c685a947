// Report text. Numbers come from aggregate(); the claims from analysis/claims.h, judged by
// Holm-corrected Welch tests with Mann-Whitney U and paired Wilcoxon beside them.
#include "analysis/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "analysis/csv.h"
#include "analysis/factors.h"
#include "analysis/figures.h"
#include "analysis/markdown.h"
#include "analysis/sensitivity.h"
#include "sim/count_text.h"

namespace battswarm::analysis {

namespace fs = std::filesystem;

namespace {

// The equal-work view's count (output.equal_work_resources, 100 by default), as the runs recorded
// it: eta_prime_equal_work = count / equal_work_energy_in. "100, 30" if runs differ; 100 when no
// run reached its count.
std::string equal_work_count(const BatchData& batch) {
  std::set<long long> counts;
  for (const auto& r : batch.runs) {
    const auto ew = r.values.find("eta_prime_equal_work"), e = r.values.find("equal_work_energy_in");
    if (ew != r.values.end() && e != r.values.end()) counts.insert(std::llround(ew->second * e->second));
  }
  if (counts.empty()) return "100";
  std::string s;
  for (long long c : counts) s += (s.empty() ? "" : ", ") + std::to_string(c);
  return s;
}

// mean r / resources_existed over a point's runs; "not recorded" for a batch without the column
// whose runs did not all collect everything (docs/analysis.md, "Completion")
std::string completion_mean(const Group& g) {
  const Stats& c = g.stats.at("completion");
  return c.n > 0 ? f4(c.mean) : std::string("not recorded");
}

// A recorded number for a reader: 4 significant digits (1.775, not 1.7752498423635406), whole
// numbers and values from 10^4 up without an exponent (20000, never 2e+04); a cell that is no
// number, or a whole number (a seed, a count), as written.
std::string readable(const std::string& cell) {
  if (cell.find_first_of(".eE") == std::string::npos) return cell;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size() || !std::isfinite(v)) return cell;
  char buf[64];
  if (std::fabs(v) >= 1e4 && std::fabs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void point_columns(std::ostringstream& md, const BatchData& batch, const Group& g) {
  md << "| " << md_text(g.key.method) << " |";
  for (const auto& e : g.key.extra) md << " " << md_text(e) << " |";
  md << " " << (g.key.swarm_size ? std::to_string(g.key.swarm_size) : "?") << " |";
  (void)batch;
}

void table_head(std::ostringstream& md, const BatchData& batch, const std::vector<std::string>& cols) {
  md << "| method |";
  for (const auto& k : batch.extra_keys) md << " " << md_text(k) << " |";
  md << " size |";
  for (const auto& c : cols) md << " " << c << " |";
  md << "\n|---|";
  for (size_t i = 0; i < batch.extra_keys.size() + 1 + cols.size(); ++i) md << "---|";
  md << "\n";
}

void stats_table(std::ostringstream& md, const BatchData& batch, const std::vector<Group>& groups,
                 const std::string& measure, bool with_r) {
  std::vector<std::string> cols = {"n", "failed", "missing", "mean", "std", "median", "q1", "q3", "CI95 low", "CI95 high"};
  if (with_r) cols.insert(cols.end(), {"r mean", "completion"});
  table_head(md, batch, cols);
  for (const auto& g : groups) {
    const Stats& s = g.stats.at(measure);
    point_columns(md, batch, g);
    md << " " << g.n_ok << " | " << g.n_failed << " | " << g.n_missing << " | " << f4(s.mean) << " | " << f4(s.std)
       << " | " << f4(s.median) << " | " << f4(s.q1) << " | " << f4(s.q3) << " | " << f4(s.ci_low) << " | "
       << f4(s.ci_high) << " |";
    if (with_r) {
      const double r = g.stats.at("resources_collected").mean;
      md << " " << f4(r) << " | " << completion_mean(g) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// mean of a measure, or "not recorded" for a batch written before the added columns
std::string recorded_mean(const BatchData& batch, const Group& g, const std::string& measure) {
  const bool added =
      std::find(added_summary_columns().begin(), added_summary_columns().end(), measure) != added_summary_columns().end();
  if (added && !batch.has_added_columns) return "not recorded";
  return f4(g.stats.at(measure).mean);
}

void drivers_table(std::ostringstream& md, const BatchData& batch, const std::vector<Group>& groups) {
  md << "## What drives η′\n\n"
        "η′ = r / E_in, with E_in = Σ(E_d + E_b) the energy put in: the starting charges plus what was charged "
        "later. Means over the ok runs (batteries). E_used / r is each run's energy used per resource, "
        "averaged; E_left is what stayed in the batteries at the end, which a method that stops early keeps. "
        "r / E_charged (eta_charged) and r / E_used (eta_used) leave the starting charge out: each run's r over "
        "what it charged at the nest after the start, or over what it used, averaged (a run that charged nothing "
        "has no r / E_charged; the count of runs that have one is in brackets when it is not n).";
  if (!batch.has_added_columns)
    md << " This batch was recorded before energy_start and energy_charged existed: they and r / E_charged read "
          "\"not recorded\".";
  md << "\n\n";
  table_head(md, batch, {"n", "η′ [95% CI]", "r / E_charged [95% CI]", "r / E_used [95% CI]", "r", "completion", "E_in",
                         "E_start", "E_charged", "E_start / E_in", "E_left", "E_used / r"});
  for (const auto& g : groups) {
    if (g.n_ok == 0) continue;
    point_columns(md, batch, g);
    const double in = g.stats.at("energy_in").mean, r = g.stats.at("resources_collected").mean;
    const std::string share =
        batch.has_added_columns ? f4(g.stats.at("energy_start").mean / in) : std::string("not recorded");
    const Stats& ec = g.stats.at("eta_charged");
    const std::string charged = !batch.has_added_columns ? std::string("not recorded")
                                : ec.n == 0              ? std::string("–")
                                                         : mean_ci(ec) + (ec.n == g.n_ok ? "" : " (" + std::to_string(ec.n) + ")");
    md << " " << g.n_ok << " | " << mean_ci(g.stats.at("eta_prime")) << " | " << charged << " | "
       << mean_ci(g.stats.at("eta_used")) << " | " << f4(r) << " | " << completion_mean(g)
       << " | " << f4(in) << " | " << recorded_mean(batch, g, "energy_start") << " | "
       << recorded_mean(batch, g, "energy_charged") << " | " << share << " | " << f4(g.stats.at("energy_left").mean)
       << " | " << f4(g.stats.at("energy_per_resource").mean) << " |\n";
  }
  md << "\n";
}

void equal_work_table(std::ostringstream& md, const BatchData& batch, const std::vector<Group>& groups) {
  md << "## η′ at equal work\n\n";
  if (!batch.has_added_columns) {
    md << "Not recorded: this batch was written before the equal-work columns (equal_work_seconds, "
          "equal_work_energy_in, eta_prime_equal_work) existed.\n\n";
    return;
  }
  const std::string count = equal_work_count(batch);
  md << "η′ up to the time each run collected its first " << count << (count == "1" ? " resource (" : " resources (") << count
     << " / the energy put in by then), beside the full run's η′, so that efficiency can be "
        "told from quitting. Only the runs that reached the count enter the equal-work columns.\n\n";
  md << "r / E_charged at equal work (eta_charged_equal_work) is the count over what was charged after the start "
        "up to then, which leaves the starting charges out (– where a run charged nothing by then).\n\n";
  table_head(md, batch, {"runs", "reached " + count, "η′ full run [95% CI]", "η′ equal work [95% CI]",
                         "r / E_charged equal work [95% CI]", "time to " + count + " (s)", "E_in to " + count,
                         "E_start"});
  int runs = 0, reached = 0;
  for (const auto& g : groups) {
    if (g.n_ok == 0) continue;
    const Stats& ew = g.stats.at("eta_prime_equal_work");
    runs += g.n_ok;
    reached += ew.n;
    point_columns(md, batch, g);
    md << " " << g.n_ok << " | " << ew.n << " | " << mean_ci(g.stats.at("eta_prime")) << " | "
       << (ew.n ? mean_ci(ew) : "–") << " | "
       << (g.stats.at("eta_charged_equal_work").n ? mean_ci(g.stats.at("eta_charged_equal_work")) : "–") << " | "
       << f4(g.stats.at("equal_work_seconds").mean) << " | " << f4(g.stats.at("equal_work_energy_in").mean) << " | "
       << f4(g.stats.at("energy_start").mean) << " |\n";
  }
  md << "\n" << reached << " of " << count_text(runs, "ok run") << " reached " << count << (count == "1" ? " resource" : " resources") << ".\n\n";
}

// the paper's claims, as today's report words them, from the judgements of the paper_claims entries
void claims_section(std::ostringstream& md, const BatchData& batch, const std::vector<Judgement>& full,
                    const std::vector<Judgement>& ew) {
  md << "## The paper's claims\n\n"
        "Each claim is a family of comparisons (method A against method B at a size). For each: the ratio of "
        "mean η′ with a 95% BCa bootstrap CI (" << kBootstrapResamples << " resamples, seeded by the values), "
        "Welch's t-test, the Mann-Whitney U test and, pairing runs by seed, the Wilcoxon signed-rank test, each "
        "Holm-corrected across the claim's family. The Holm-corrected Welch p decides at 0.05: a comparison is "
        "significantly for the claim, not detectably different, or significantly against it; \"MWU/Wilcoxon "
        "differ\" marks a comparison the other tests classify differently. With few runs the rank tests have a "
        "floor: the smallest two-sided p of the exact signed-rank test with n pairs is 2 / 2^n (0.031 with 6 "
        "pairs, 0.002 with 10), and of the exact Mann-Whitney U test (at most 8 runs on a side) 2 / C(n + m, n); "
        "with more runs U takes the normal approximation (smallest p 1.8e-4 for 10 against 10). So after Holm "
        "over a large family they may not reach 0.05 where Welch does. Cells: mean η′ [95% t CI], completion "
        "(r / the resources that existed). A claim "
        "is \"cannot be judged\" when a method it needs is absent, or when it would hold on the comparisons "
        "made but some could not be made (listed as not testable: the methods ran at that size, but a side "
        "has no value, as at equal work when no run reached the count). Stability: the share of seed resamples "
        "(the batch's seeds drawn with replacement) that give the same verdict; below 80% it is fragile.\n\n";
  std::string split = "\x01";
  for (const Judgement& j : full) {
    if (j.claim == 0) continue;
    if (j.split != split && !batch.extra_keys.empty()) md << "### " << j.split << "\n\n";
    split = j.split;
    md << "**Claim " << j.claim << "**: " << j.statement << ". **" << j.verdict << "**: " << j.reason << ".\n\n"
       << "Stability: " << stability_text(j) << ".\n\n" << j.evidence << "\n";
  }
  md << "## The claims at equal work\n\n";
  if (!batch.has_added_columns) {
    md << "Not recorded (the batch has no equal-work columns).\n\n";
    return;
  }
  md << "The same tests on η′ up to each run's " << equal_work_count(batch)
     << "th resource, over the runs that reached it (a run that never did is left out, which favours "
        "methods that quit early less than the full-run η′ does).\n\n";
  split = "\x01";
  for (const Judgement& j : ew) {
    if (j.claim == 0) continue;
    if (j.split != split) {
      if (split != "\x01") md << "\n";
      if (!batch.extra_keys.empty()) md << "### " << j.split << "\n\n";
    }
    split = j.split;
    md << "- **Claim " << j.claim << "**: **" << j.verdict << "**: " << j.reason << " (stability " << stability_text(j) << ").\n";
  }
  md << "\n";
}

// a one-factor batch: every method's gain over the baseline at each level and size (as the study
// report and the sensitivity figure give them), so the folder's own report answers "per level"
void gain_section(std::ostringstream& md, const BatchData& batch, const std::vector<Group>& groups) {
  Factor f;
  try {
    f = sensitivity_factor(batch);
  } catch (const InputError&) {
    return;  // no factor, or several: the declared factor effects say more
  }
  const std::vector<Gain> gains = gains_over_baseline(groups, f);
  if (gains.empty()) return;
  md << "## Gain over the baseline per level of " << md_text(f.name()) << "\n\n"
     << "Each method's ratio of mean η′ to the baseline's at the same level and size, 95% BCa CI; Welch's t-test "
        "Holm-corrected over the table: ▲ significantly above 1, ▼ below, no mark not detectably different.\n\n";
  md << "| method | size |";
  for (const auto& l : f.levels) md << " " << md_text(f.keys[0]) << "=" << md_text(l) << " |";
  md << "\n|---|---|";
  for (size_t i = 0; i < f.levels.size(); ++i) md << "---|";
  md << "\n";
  std::vector<std::pair<std::string, long long>> order;
  for (const auto& g : gains)
    if (std::find(order.begin(), order.end(), std::make_pair(g.method, g.size)) == order.end()) order.push_back({g.method, g.size});
  for (const auto& row : order) {
    const std::string& m = row.first;  // not a structured binding: clang 14 (the fuzz build) cannot capture one
    const long long size = row.second;
    md << "| " << md_text(m) << " | " << size << " |";
    for (size_t l = 0; l < f.levels.size(); ++l) {
      const auto it = std::find_if(gains.begin(), gains.end(),
                                   [&](const Gain& g) { return g.method == m && g.size == size && g.level == int(l); });
      const char* mark = it == gains.end() ? "" : it->c.direction == Direction::For ? " ▲" : it->c.direction == Direction::Against ? " ▼" : "";
      md << " " << (it == gains.end() ? std::string("–") : ratio_ci_text(it->c) + mark) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

std::string where_text(const Judgement& j) { return j.split.empty() ? "all runs" : j.split; }

// the declared entries that are not the paper's claims: one section each
void declared_section(std::ostringstream& md, const Declaration& d, const std::vector<Judgement>& js,
                      const std::vector<Judgement>& also) {
  md << "## Declared analyses\n\n";
  md << "From " << md_text(d.source) << ". Comparisons: Holm-corrected over each entry's family, the declared test deciding "
        "at 0.05; equivalence: TOST (two one-sided Welch tests) against the stated margin; factor effects: the gain "
        "at each level, its change between levels and over the trend (95% BCa CIs), and the interaction F test of "
        "the two-way model (docs/analysis.md). Stability: the share of " << d.stability_resamples
     << " seed resamples giving the same verdict; fragile below 80%.\n\n";
  md << "| analysis | where | kind | verdict | stability |\n| --- | --- | --- | --- | --- |\n";
  for (const auto* list : {&js, &also})
    for (const Judgement& j : *list)
      md << "| " << (j.claim ? "claim " + std::to_string(j.claim) + ": " : std::string()) << j.entry << " | " << where_text(j) << " | " << j.kind << " | " << j.verdict << " | " << stability_text(j) << " |\n";
  md << "\n";
  for (const Judgement& j : js) {
    if (j.claim) continue;
    md << "### " << j.entry << (j.split.empty() ? "" : " (" + j.split + ")") << "\n\n";
    if (!j.statement.empty()) md << j.statement << ". ";
    md << "**" << j.verdict << "**: " << j.reason << ". Stability: " << stability_text(j) << ".\n\n" << j.evidence << "\n";
  }
  for (const Judgement& j : also)
    if (!j.claim) md << "- " << j.entry << (j.split.empty() ? "" : " (" + j.split + ")") << ": **" << j.verdict << "**: " << j.reason << ".\n";
  md << "\n";
}

// no declaration: every method against the baseline at every point where both ran, one Holm family
void automatic_section(std::ostringstream& md, const BatchData& batch, const std::vector<Group>& groups) {
  std::set<std::string> methods;
  for (const auto& g : groups)
    if (g.n_ok > 0 && g.key.method != "baseline") methods.insert(g.key.method);
  md << "## Each method against the baseline\n\n";
  bool baseline = false;
  for (const auto& g : groups) baseline = baseline || (g.n_ok > 0 && g.key.method == "baseline");
  if (!baseline || methods.empty()) {
    md << "Not made: the batch " << (baseline ? "has no method besides the baseline" : "has no baseline run")
       << ". Declare comparisons in the batch's `analysis:` section (docs/analysis.md).\n\n";
    return;
  }
  std::vector<std::string> ms(methods.begin(), methods.end());
  std::sort(ms.begin(), ms.end(), [](const std::string& a, const std::string& b) {
    return method_rank(a) != method_rank(b) ? method_rank(a) < method_rank(b) : a < b;
  });
  Declaration d;
  ComparisonDecl c;
  c.name = "each method against the baseline";
  c.treatment = {{"method", ms, false, {}}};
  c.reference = {{"method", {"baseline"}, false, {}}};
  d.comparisons.push_back(c);
  const auto js = evaluate(d, batch, groups, {});
  md << "No analysis is declared for this batch, so this table compares every method with the baseline at every "
        "point where both ran, on η′: ratio of means with its 95% BCa CI, Welch's t-test deciding, Holm-corrected "
        "over the whole table (MWU and the paired Wilcoxon beside it). Cells: mean η′ [95% t CI], completion. "
        "Declare your own question in the batch's `analysis:` section or with `report --analysis FILE` "
        "(docs/analysis.md).\n\n";
  for (const Judgement& j : js) md << j.counts.text() << ".\n\n" << j.evidence << "\n";
}

}  // namespace

std::string batch_report(const BatchData& batch, const std::vector<Group>& groups, const Declaration& decl) {
  std::ostringstream md;
  int ok = 0, failed = 0, missing = 0;
  for (const auto& r : batch.runs) {
    ok += r.status == "ok";
    failed += r.status == "failed";
    missing += r.status == "missing";
  }
  md << "# battswarm report: " << md_text(batch.dir) << "\n\n";
  md << "## Runs\n\n";
  md << "- runs: " << ok + failed + missing << " (" << ok << " ok, " << failed << " failed, " << missing
     << " missing: listed as missing in runs.csv or only in manifest.csv)\n";
  if (batch.manifest_runs >= 0)
    md << "- manifest.csv runs: " << batch.manifest_runs << "\n";
  else
    md << "- no manifest.csv: runs that runs.csv does not list cannot be counted\n";
  md << "- failed and missing runs are counted per point below and never enter the statistics\n";
  if (!batch.extra_keys.empty()) {
    md << "- other swept keys (points are grouped by them too): ";
    for (size_t i = 0; i < batch.extra_keys.size(); ++i) md << (i ? ", " : "") << md_text(batch.extra_keys[i]);
    md << "\n";
    const auto factors = batch_factors(batch);
    for (const auto& f : factors)
      if (f.keys.size() > 1) md << "- zip group (its keys vary together): " << md_text(f.name()) << "\n";
  }
  md << "\n";
  // the declared analyses lead; without any, one automatic comparison table
  if (decl.empty()) {
    automatic_section(md, batch, groups);
  } else {
    check_declaration(decl, batch);
    EvalOptions o;
    o.stability_resamples = decl.stability_resamples;
    const std::vector<Judgement> js = evaluate(decl, batch, groups, o);
    std::vector<Judgement> also;
    std::vector<std::vector<Judgement>> also_paper;
    for (const auto& m : decl.also_measures) {
      if ((m.rfind("eta_prime_equal_work", 0) == 0 || m.rfind("eta_charged", 0) == 0) && !batch.has_added_columns) continue;
      o.measure = m;
      auto more = evaluate(decl, batch, groups, o);
      for (auto& j : more) j.entry += " on " + md_text(m);
      also_paper.push_back(more);
      also.insert(also.end(), more.begin(), more.end());
    }
    declared_section(md, decl, js, also);
    if (std::any_of(js.begin(), js.end(), [](const Judgement& j) { return j.claim > 0; })) {
      std::vector<Judgement> ew;
      for (size_t i = 0; i < decl.also_measures.size() && i < also_paper.size(); ++i)
        if (decl.also_measures[i] == "eta_prime_equal_work") ew = also_paper[i];
      claims_section(md, batch, js, ew);
    }
  }
  gain_section(md, batch, groups);
  md << "## Statistics per point\n\n";
  md << "Per (method, swarm size" << (batch.extra_keys.empty() ? "" : ", swept keys")
     << "), over the ok runs: n, mean, sample std (n - 1), median and quartiles (type 7, linear "
        "interpolation), and the 95% CI of the mean, mean ± t(0.975, n - 1) · std / √n. "
        "– marks a value that needs more runs (std and CI need n ≥ 2).\n\n";
  md << "### η′ = r / Σ(E_d + E_b) (resources / battery): fig1, fig2\n\n";
  stats_table(md, batch, groups, "eta_prime", true);
  md << "### η = r / t (resources / s): figure eta\n\n";
  stats_table(md, batch, groups, "eta", false);
  md << "### resources collected r (completion = r / the resources that existed in the run): figure collected\n\n";
  stats_table(md, batch, groups, "resources_collected", true);
  drivers_table(md, batch, groups);
  equal_work_table(md, batch, groups);
  md << fidelity_section(batch, groups);
  return md.str();
}

std::string run_report(const std::string& dir) {
  const std::string path = (fs::path(dir) / "summary.csv").string();
  const CsvTable t = CsvTable::read(path, false, size_t(1) << 20);  // one row: 1 MiB is ample
  t.require(summary_column_readings().back());  // older runs lack the added columns
  if (t.rows() != 1) throw InputError(path + ": expected one row, got " + std::to_string(t.rows()));
  // the table shows the cells as written, so each must be what its column holds (nan and inf never are)
  for (const auto& c : summary_columns()) {
    if (!t.has(c) || c == "method" || c == "stop_reason") continue;
    const bool ew = std::find(equal_work_columns().begin(), equal_work_columns().end(), c) != equal_work_columns().end();
    if (!ew) t.num(0, t.col(c));
    else t.num_opt(0, t.col(c));
  }
  std::ostringstream md;
  md << "# battswarm report: " << md_text(dir) << " (one run)\n\n| key | value |\n| --- | --- |\n";
  for (const auto& c : summary_columns())
    md << "| " << c << " | "
       << (t.has(c) ? (t.str(0, t.col(c)).empty() ? "–" : md_text(readable(t.str(0, t.col(c))))) : "not recorded") << " |\n";
  const double r = t.num(0, t.col("resources_collected"));
  const bool has_existed = t.has("resources_existed");
  const double existed = has_existed ? t.num(0, t.col("resources_existed")) : 0.0;
  const std::string share = existed > 0 ? f4(r / existed) : std::string("not recorded");
  md << "| r / resources existed | " << share << " |\n\n";
  md << "η′ = " << readable(t.str(0, t.col("eta_prime"))) << " resources / battery with r = " << f4(r);
  if (has_existed) md << " of " << f4(existed) << " that existed (" << share << ")";
  md << ".\n\n";
  md << "The paper's claims compare methods over swarm sizes and seeds: they need a batch folder "
        "(runs.csv) and cannot be judged from one run.\n";
  return md.str();
}

std::string write_report(const std::string& dir, const std::string& analysis_file) {
  return write_report_to(dir, analysis_file, (fs::path(dir) / "report.md").string());
}

std::string write_report_to(const std::string& dir, const std::string& analysis_file, const std::string& out) {
  const DirKind kind = detect_dir(dir);
  std::string text;
  if (kind == DirKind::Batch) {
    const BatchData batch = load_batch(dir);
    const Declaration decl = analysis_file.empty() ? batch_declaration(dir) : load_declaration_file(analysis_file);
    text = batch_report(batch, aggregate(batch), decl);
  } else {
    if (!analysis_file.empty())
      throw InputError(dir + ": --analysis needs a batch folder (runs.csv); one run has nothing to compare");
    text = run_report(dir);
  }
  write_text_guarded(out, text, is_report_file);
  return out;
}

bool is_report_file(const std::string& file) {
  char head[32] = {};
  std::FILE* f = std::fopen(file.c_str(), "rb");
  const size_t n = f ? std::fread(head, 1, sizeof head - 1, f) : 0;
  if (f) std::fclose(f);
  const std::string_view h(head, n);
  return h.starts_with("# battswarm report: ") || h.starts_with("# battswarm study: ");
}

}  // namespace battswarm::analysis
