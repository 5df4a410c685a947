// The battswarm figures: for a batch folder (runs.csv) fig1, fig2, eta, collected; for a run
// folder (summary.csv) resources, energy, thresholds, states. Each figure is written as
// DIR/figures/NAME.{png,svg,pdf} plus the data behind it as DIR/figures/NAME.csv.
#pragma once

#include <string>
#include <vector>

#include "analysis/plot.h"

namespace battswarm::analysis {

enum class DirKind { Batch, Run };

// Batch if DIR/runs.csv exists, Run if DIR/summary.csv does; InputError otherwise.
DirKind detect_dir(const std::string& dir);
const std::vector<std::string>& figure_names(DirKind kind);
const std::vector<std::string>& figure_formats();  // png, svg, pdf

struct PlotResult {
  std::vector<std::string> written;  // every file written, figures and their CSVs
  std::vector<std::string> notes;    // skipped figures and why, absent methods, legend places
  int series_drawn = 0, legend_entries = 0;  // summed over the figures drawn
};

// Draws `figure` ("all" or one name of figure_names(kind)) in `formats`. Throws InputError on an
// unknown figure or format (for this kind of folder) and on malformed input files. A figure whose
// methods (or rows) are absent from the data is skipped with a note.
PlotResult plot_dir(const std::string& dir, const std::string& figure,
                    const std::vector<std::string>& formats);

// Display name, colour and dash of a method, shared by every figure and the report.
std::string method_label(const std::string& method);
Rgb method_color(const std::string& method);
bool method_dashed(const std::string& method);

}  // namespace battswarm::analysis
