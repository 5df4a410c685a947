// The battswarm figures: for a batch folder (runs.csv) fig1, fig2, eta, collected; for a run
// folder (summary.csv) resources, energy, thresholds, states. Each figure is written as
// DIR/figures/NAME.{png,svg,pdf} plus the data behind it as DIR/figures/NAME.csv.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "analysis/plot.h"

namespace battswarm::analysis {

enum class DirKind { Batch, Run };

// Batch if DIR/runs.csv exists, Run if DIR/summary.csv does; InputError otherwise.
DirKind detect_dir(const std::string& dir);
const std::vector<std::string>& figure_names(DirKind kind);
const std::vector<std::string>& figure_formats();  // png, svg, pdf
// InputError naming the choices when `formats` is empty or holds one that is not figure_formats()'.
void check_formats(const std::vector<std::string>& formats);

struct PlotResult {
  std::vector<std::string> written;  // every file written, figures and their CSVs
  std::vector<std::string> notes;    // skipped figures and why, absent methods, legend places
  int series_drawn = 0, legend_entries = 0;  // summed over the figures drawn
};

// Draws `figure` ("all" or one name of figure_names(kind)) in `formats` into `out_dir` (empty:
// DIR/figures). Throws InputError on an unknown figure or format (for this kind of folder) and on
// malformed input files. A figure whose methods (or rows) are absent from the data is skipped with
// a note.
PlotResult plot_dir(const std::string& dir, const std::string& figure,
                    const std::vector<std::string>& formats, const std::string& out_dir = "");

// One figure and the data behind it, as every figure writer hands it to emit_figure.
struct FigureData {
  Chart chart;
  std::vector<Chart> panels;  // when not empty, the figure is these panels (chart unused)
  int columns = 2;
  std::vector<std::string> csv_header;
  std::vector<std::vector<std::string>> csv_rows;
};

// Writes `fig` as OUT/NAME.{formats} and OUT/NAME.csv (OUT: out_dir, or DIR/figures when empty),
// a chart of one x value laid out by single_level_layout; adds the files and a note to `res`.
// The files are added to their folder's list (record_figures) as soon as they are written.
void emit_figure(const FigureData& fig, const std::string& dir, const std::string& out_dir, const std::string& name,
                 const std::vector<std::string>& formats, PlotResult& res);

// plot -o OUT: "" when OUT may take figures (absent, an empty folder, or one holding only files an
// earlier `plot` listed in OUT/.battswarm-figures), else why not, naming the first foreign file.
// default_folder: OUT is DIR/figures (plot without -o): the same rule, no symlink, and the message
// suggests -o.
std::string figures_dir_refusal(const std::string& out_dir, bool default_folder = false);
// Adds `written` (files in OUT) to OUT/.battswarm-figures, the list figures_dir_refusal trusts.
void record_figures(const std::string& out_dir, const std::vector<std::string>& written);
inline constexpr const char* kFiguresListName = ".battswarm-figures";
// The file names OUT/.battswarm-figures lists: empty when there is none or it is not a regular file
// (a link is never followed). Throws when the list cannot be read or is implausibly large.
std::set<std::string> figures_list(const std::string& out_dir);

// Display name, colour and dash of a method, shared by every figure and the report.
std::string method_label(const std::string& method);
Rgb method_color(const std::string& method);
bool method_dashed(const std::string& method);

}  // namespace battswarm::analysis
