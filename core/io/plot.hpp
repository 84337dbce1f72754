#pragma once
// PNG charts for reports: line plots (force histories, convergence, error vs runtime) and scatter
// plots of particles coloured by a field (chip pictures like seed Fig. 5b and 8).
#include <cmath>
#include <string>
#include <vector>

#include "core/io/colormap.hpp"

namespace sphcut::io {

/// One named curve; x and y must have equal length. Non-finite points break the line.
struct PlotSeries {
  std::string label;  ///< legend text; empty = not in the legend
  std::vector<double> x, y;
  /// Extension: how the curve is drawn (solid line, dashed line e.g. for a reference, or points
  /// only e.g. for measurements).
  enum class Style { kLine, kDashed, kPoints } style = Style::kLine;
};

struct LinePlotOptions {
  std::string title, x_label, y_label;   ///< UTF-8; ° and µ are drawn
  int width_px = 1000, height_px = 600;  ///< 200..20000 each
  bool log_x = false, log_y = false;     ///< for error-vs-runtime plots; points <= 0 are skipped
  bool markers = false;                  ///< draw a dot at each point
  // Extensions beyond the shared contract (defaults keep the contract's behaviour):
  double x_min = NAN, x_max = NAN, y_min = NAN, y_max = NAN;  ///< axis limits; NaN = from the data
  double x_tick_step = NAN, y_tick_step = NAN;  ///< linear axes only (> 0, e.g. 90 for angles); NaN = auto
  double shade_x_min = NAN, shade_x_max = NAN;  ///< light vertical band, e.g. the steady-state window
};

/// PNG line chart: axes, ticks with numbers, axis labels, title, legend (when any label is set).
/// Throws InvalidArgument for mismatched x/y sizes ("series[i].y"), bad sizes or limits ("x_max",
/// "x_min" on a log axis, "x_tick_step", ...), std::runtime_error on I/O failure.
void write_line_plot_png(const std::string& path, const std::vector<PlotSeries>& series,
                         const LinePlotOptions& options);

struct ScatterPlotOptions {
  std::string title, colorbar_label;
  double value_min = NAN, value_max = NAN;  ///< colour range; NaN = auto from data
  int width_px = 1000, height_px = 700;     ///< 200..20000 each
  double point_radius_px = 2.0;             ///< > 0
  // Extensions beyond the shared contract (defaults keep the contract's behaviour):
  std::string x_label, y_label;   ///< axis titles, empty = none
  double coordinate_scale = 1.0;  ///< multiplies x, y for tick labels only (1e3: metres shown as mm)
  ColorMap colormap = ColorMap::kViridis;
};

/// PNG of points (x, y) coloured by value, equal aspect ratio, with a numbered colour bar.
/// NaN values are drawn grey. Throws InvalidArgument when sizes differ ("y", "value") or options
/// are out of range, std::runtime_error on I/O failure.
void write_scatter_png(const std::string& path, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& value, const ScatterPlotOptions& options);

}  // namespace sphcut::io
