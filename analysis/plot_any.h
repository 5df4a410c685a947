// Figures of any question: any summary measure against any swept key, split by another key and
// faceted by a third (`plot DIR --x KEY --y MEASURE [--by KEY] [--facet KEY]`), and the gain of one
// method over another against a key (`plot DIR --figure gain --of A --over B --x KEY`).
#pragma once

#include <string>
#include <vector>

#include "analysis/data.h"
#include "analysis/figures.h"

namespace battswarm::analysis {

struct MeasurePlot {
  std::string x, y;         // a key of allowed_keys(), a measure of measure_names()
  std::string by, facet;    // keys, or "" (by: "method" when methods vary and neither x nor facet is it)
  bool logx = false, logy = false;
};

struct GainPlot {
  std::string of, over;     // methods: the mean of `of`'s runs over the mean of `over`'s
  std::string x;
  std::string y = "eta_prime";
  std::string by, facet;
  bool logx = false, logy = false;
};

// The keys a batch's runs can be drawn against or split by: method, swarm.size, then its other
// swept keys as runs.csv names them (each key of a zip on its own); never seed.
std::vector<std::string> allowed_keys(const BatchData& batch);

// The figure's file name (without extension): MEASURE_vs_X[_by_BY][_facet_F][_logx][_logy], and
// gain_OF_over_OVER_MEASURE_vs_X[...]; characters other than letters, digits and ._+- become _.
std::string measure_figure_name(const MeasurePlot& p);
std::string gain_figure_name(const GainPlot& p);

// Draws the figure of batch folder `dir` into out_dir (empty: DIR/figures), with its CSV beside it.
// Each point is the mean of the runs at it with a 95 % CI (Student t; for a proportion such as
// completion the BCa bootstrap, inside [0, 1]), the runs themselves as faint dots. Throws
// InputError naming the flag and the allowed keys or measures for a name the batch does not have.
PlotResult plot_measure(const std::string& dir, const MeasurePlot& p, const std::vector<std::string>& formats,
                        const std::string& out_dir = "");
// Each point the ratio of mean measure (of / over) with its 95 % BCa bootstrap CI (the two methods'
// runs resampled independently, analysis/bootstrap.h), a grey line at 1.
PlotResult plot_gain(const std::string& dir, const GainPlot& p, const std::vector<std::string>& formats,
                     const std::string& out_dir = "");

}  // namespace battswarm::analysis
