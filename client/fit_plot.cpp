#include "client/fit_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "core/io/plot.hpp"

namespace sphcut::cli {

void write_fit_plot_png(const std::string& path, const FitPlotData& d) {
  if (d.feed_um.empty()) throw InvalidArgument("--plot", "the fit has no runs to draw");
  if (d.fc_n_per_mm.size() != d.feed_um.size() || d.ft_n_per_mm.size() != d.feed_um.size())
    throw InvalidArgument("--plot", "one Fc and one Ft per run are needed");
  const double h_max_um = 1.1 * *std::max_element(d.feed_um.begin(), d.feed_um.end());
  auto line = [&](const char* force, double intercept, double slope_per_mm) {
    char label[120];
    std::snprintf(label, sizeof label, "fit %s = %.1f %c %.0f h (h in mm)", force, intercept,
                  slope_per_mm < 0 ? '-' : '+', std::abs(slope_per_mm));
    // N/mm at h in um: intercept + slope (N/mm^2) * h (mm)
    return io::PlotSeries{label,
                          {0.0, h_max_um},
                          {intercept, intercept + slope_per_mm * h_max_um * 1e-3},
                          io::PlotSeries::Style::kLine};
  };
  std::vector<io::PlotSeries> series{
      io::PlotSeries{"Fc (" + d.points + ")", d.feed_um, d.fc_n_per_mm, io::PlotSeries::Style::kPoints},
      io::PlotSeries{"Ft (" + d.points + ")", d.feed_um, d.ft_n_per_mm, io::PlotSeries::Style::kPoints},
      line("Fc", d.kte_n_per_mm, d.ktc_n_per_mm2), line("Ft", d.kre_n_per_mm, d.kfc_n_per_mm2)};
  io::LinePlotOptions o;
  o.title = d.title;
  o.x_label = "uncut chip thickness h (µm)";
  o.y_label = "force per width of cut (N/mm)";
  o.x_min = 0;
  o.x_max = h_max_um;
  double y_max = 0;
  for (const auto& s : series)
    for (double y : s.y) y_max = std::max(y_max, y);
  o.y_min = std::min(0.0, std::min(d.kte_n_per_mm, d.kre_n_per_mm));
  o.y_max = 1.05 * y_max;
  io::write_line_plot_png(path, series, o);
}

}  // namespace sphcut::cli
