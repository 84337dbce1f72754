#pragma once
// The picture of a coefficient fit, as seed Figure 13: the runs' cutting and feed forces per mm of
// width against the uncut chip thickness, with the fitted lines drawn from h = 0 so that their
// intercepts, the edge coefficients Kte and Kre, show.
#include <string>
#include <vector>

namespace sphcut::cli {

struct FitPlotData {
  std::string title;
  std::vector<double> feed_um, fc_n_per_mm, ft_n_per_mm;  ///< one entry per run (or CSV row)
  std::string points = "runs";                            ///< what a point is, for the legend
  double kte_n_per_mm = 0, ktc_n_per_mm2 = 0, kre_n_per_mm = 0, kfc_n_per_mm2 = 0;
};

/// Writes the PNG; InvalidArgument when the run vectors differ in length or are empty.
void write_fit_plot_png(const std::string& path, const FitPlotData& data);

}  // namespace sphcut::cli
