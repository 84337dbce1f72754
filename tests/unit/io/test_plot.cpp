// Plot writers: PNG files of the requested size whose curves and points land where the data says.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/io/axis_ticks.hpp"
#include "core/io/plot.hpp"
#include "io_test_paths.hpp"

namespace sphcut::io {
namespace {

int count_colour(const PngImage& img, Rgb c, int x_end) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < x_end; ++x) n += img.pixel(x, y) == c;
  return n;
}

TEST(AxisTicks, LinearTicksAreNiceAndCoverTheRange) {
  const Ticks t = linear_ticks(0.3, 9.3, 6);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 10.0);
  ASSERT_EQ(t.values.size(), 6u);
  EXPECT_EQ(t.labels[1], "2");
  const Ticks inside = linear_ticks(0.13, 0.61, 6, false);
  EXPECT_DOUBLE_EQ(inside.lo, 0.13);
  EXPECT_NEAR(inside.values.front(), 0.2, 1e-12);
  EXPECT_EQ(inside.labels.front(), "0.2");
  EXPECT_EQ(linear_ticks(-1.0, 1.5, 6).labels[0], "-1.0");  // step 0.5 needs one decimal
}

TEST(AxisTicks, DegenerateRangeStillGivesTicks) {
  const Ticks t = linear_ticks(5.0, 5.0, 6);
  EXPECT_LT(t.lo, 5.0);
  EXPECT_GT(t.hi, 5.0);
  EXPECT_GE(t.values.size(), 2u);
}

TEST(AxisTicks, LogTicksAreDecadesWithCompactLabels) {
  const Ticks t = log_ticks(3e-4, 2e2);
  EXPECT_DOUBLE_EQ(t.lo, 1e-4);
  EXPECT_DOUBLE_EQ(t.hi, 1e3);
  ASSERT_EQ(t.labels.size(), 8u);
  EXPECT_EQ(t.labels[0], "1e-4");
  EXPECT_EQ(t.labels[1], "0.001");
  EXPECT_EQ(t.labels[7], "1000");
  EXPECT_EQ(format_tick(2.5e-5, 5e-6), "2.5e-5");
  EXPECT_EQ(format_tick(1.2e9, 2e8), "1.2e9");
}

TEST(LinePlot, WritesRequestedSizeWithCurveAndWhiteMargins) {
  PlotSeries flat{"flat", {0.0, 1.0, 2.0}, {0.5, 0.5, 0.5}};
  PlotSeries ramp{"ramp", {0.0, 2.0}, {0.0, 1.0}};
  LinePlotOptions o;
  o.title = "Cutting force";
  o.x_label = "time (µs)";
  o.y_label = "Fc (N/mm)";
  const std::string path = test::output_path("line.png");
  write_line_plot_png(path, {flat, ramp}, o);
  const PngImage img = PngImage::read_png(path);
  ASSERT_EQ(img.width(), 1000);
  ASSERT_EQ(img.height(), 600);
  EXPECT_EQ(img.pixel(0, 0), kWhite);
  EXPECT_EQ(img.pixel(999, 599), kWhite);
  // The flat series is one horizontal run of its colour spanning most of the plot width.
  const Rgb c0 = series_color(0);
  int best_row = 0;
  for (int y = 0; y < img.height(); ++y) {
    int run = 0;
    for (int x = 0; x < img.width(); ++x) run += img.pixel(x, y) == c0;
    best_row = std::max(best_row, run);
  }
  EXPECT_GT(best_row, 600);
  EXPECT_GT(count_colour(img, series_color(1), img.width()), 500);
}

TEST(LinePlot, LogAxesSkipNonPositivePoints) {
  PlotSeries s{"err", {1e-3, 1e-2, 0.0, 1e-1, 1.0}, {1e2, 1e1, 5.0, 1.0, 1e-1}};
  LinePlotOptions o;
  o.log_x = o.log_y = true;
  o.markers = true;
  const std::string path = test::output_path("line_log.png");
  write_line_plot_png(path, {s}, o);
  EXPECT_GT(count_colour(PngImage::read_png(path), series_color(0), 1000), 300);
}

TEST(AxisTicks, FixedStepForAngles) {
  const Ticks t = linear_ticks_with_step(0.0, 360.0, 90.0, false);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"0", "90", "180", "270", "360"}));
  EXPECT_DOUBLE_EQ(t.hi, 360.0);
  EXPECT_EQ(linear_ticks_with_step(0.0, 1.0, 1e-9).values.size(), linear_ticks(0.0, 1.0, 6).values.size());
}

TEST(LinePlot, StylesLimitsAndShadedBand) {
  // Same data three times: solid, dashed, points. Dashes ink less than a solid line but far more
  // than nothing; points ink only around the samples.
  std::vector<double> x, y;
  for (int i = 0; i <= 360; i += 5) x.push_back(i), y.push_back(100 * std::sin(i * 3.14159265 / 180));
  auto ink_of = [&](PlotSeries::Style st, const std::string& name) {
    LinePlotOptions o;
    o.x_min = 0, o.x_max = 360, o.x_tick_step = 90;
    o.shade_x_min = 90, o.shade_x_max = 180;
    PlotSeries ser{"", x, y, st};
    write_line_plot_png(test::output_path(name), {ser}, o);
    const PngImage img = PngImage::read_png(test::output_path(name));
    EXPECT_GT(count_colour(img, {232, 240, 250}, img.width()), 10000);  // the band
    return count_colour(img, series_color(0), img.width());
  };
  const int solid = ink_of(PlotSeries::Style::kLine, "style_line.png");
  const int dashed = ink_of(PlotSeries::Style::kDashed, "style_dashed.png");
  const int points = ink_of(PlotSeries::Style::kPoints, "style_points.png");
  EXPECT_LT(dashed, 0.8 * solid);
  EXPECT_GT(dashed, 0.4 * solid);
  EXPECT_GT(points, 73 * 10);  // 73 discs of radius 4 px
  EXPECT_NE(points, solid);
}

TEST(LinePlot, BadLimitsNameTheField) {
  auto field_of = [](const LinePlotOptions& o) {
    try {
      write_line_plot_png(test::output_path("bad_limits.png"), {{"a", {1, 2}, {1, 2}}}, o);
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return std::string("<no throw>");
  };
  LinePlotOptions o;
  o.y_min = 5, o.y_max = 1;
  EXPECT_EQ(field_of(o), "y_max");
  o = {};
  o.log_x = true, o.x_min = 0.0;
  EXPECT_EQ(field_of(o), "x_min");
  o = {};
  o.y_tick_step = -1;
  EXPECT_EQ(field_of(o), "y_tick_step");
}

TEST(LinePlot, MismatchedSeriesNamesTheField) {
  try {
    write_line_plot_png(test::output_path("bad.png"), {{"a", {1, 2}, {1}}}, {});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "series[0].y");
  }
}

// Whether some pixel with x0 <= x < x1 is within 6 levels per channel of c.
bool has_near_colour(const PngImage& img, Rgb c, int x0, int x1) {
  for (int y = 0; y < img.height(); ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgb p = img.pixel(x, y);
      if (std::abs(p.r - c.r) <= 6 && std::abs(p.g - c.g) <= 6 && std::abs(p.b - c.b) <= 6) return true;
    }
  return false;
}

// Centroid of the pixels of colour c left of x_end.
std::pair<double, double> centroid(const PngImage& img, Rgb c, int x_end) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < x_end; ++x)
      if (img.pixel(x, y) == c) sx += x + 0.5, sy += y + 0.5, n += 1;
  return {n > 0 ? sx / n : NAN, n > 0 ? sy / n : NAN};
}

TEST(ScatterPlot, EqualAspectAndColourByValue) {
  // Three points: origin (low value), (1, 0) (mid), (0, 1) (high); jet gives distinct pure colours.
  ScatterPlotOptions o;
  o.title = "von Mises stress";
  o.colorbar_label = "MPa";
  o.point_radius_px = 6.0;
  o.colormap = ColorMap::kJet;
  o.value_min = 0.0;
  o.value_max = 1.0;
  const std::string path = test::output_path("scatter.png");
  write_scatter_png(path, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {0.125, 0.5, 0.875}, o);
  const PngImage img = PngImage::read_png(path);
  ASSERT_EQ(img.width(), 1000);
  ASSERT_EQ(img.height(), 700);
  const int x_end = 800;  // the colour bar lies to the right of this
  const auto lo = centroid(img, colormap_color(ColorMap::kJet, 0.125), x_end);
  const auto hi = centroid(img, colormap_color(ColorMap::kJet, 0.875), x_end);
  const auto mid = centroid(img, colormap_color(ColorMap::kJet, 0.5), x_end);
  ASSERT_TRUE(std::isfinite(lo.first) && std::isfinite(hi.first) && std::isfinite(mid.first));
  const double dx = mid.first - lo.first, dy = lo.second - hi.second;  // y grows downwards
  EXPECT_GT(dx, 300.0);
  EXPECT_NEAR(dx, dy, 1.5);
  EXPECT_NEAR(mid.second, lo.second, 1.0);
  // The colour bar, right of the points, shows both ends of the map.
  EXPECT_TRUE(has_near_colour(img, colormap_color(ColorMap::kJet, 1.0), x_end, img.width()));
  EXPECT_TRUE(has_near_colour(img, colormap_color(ColorMap::kJet, 0.0), x_end, img.width()));
  EXPECT_FALSE(has_near_colour(img, colormap_color(ColorMap::kJet, 1.0), 0, x_end));
}

TEST(ScatterPlot, RejectsSizeMismatchAndInvertedRange) {
  EXPECT_THROW(write_scatter_png(test::output_path("bad.png"), {0, 1}, {0}, {0, 1}, {}), InvalidArgument);
  ScatterPlotOptions o;
  o.value_min = 2.0;
  o.value_max = 1.0;
  try {
    write_scatter_png(test::output_path("bad.png"), {0, 1}, {0, 1}, {0, 1}, o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "value_max");
  }
}

TEST(ScatterPlot, SinglePointIsCentredInItsFrame) {
  ScatterPlotOptions o;
  o.point_radius_px = 5.0;
  const std::string path = test::output_path("scatter_one.png");
  write_scatter_png(path, {2e-3}, {1e-3}, {7.0}, o);
  const PngImage img = PngImage::read_png(path);
  const auto c = centroid(img, colormap_color(ColorMap::kViridis, 0.5), 800);  // degenerate range: mid colour
  ASSERT_TRUE(std::isfinite(c.first));
  EXPECT_GT(c.first, 100.0);
  EXPECT_GT(c.second, 100.0);
  EXPECT_LT(c.second, 600.0);
}

TEST(ScatterPlot, ChipLikeCloudForVisualCheck) {
  // A workpiece strip plus a curled chip, coloured by a made-up stress: written for eyeballing.
  std::vector<double> x, y, v;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 20; ++j) {
      x.push_back(i * 10e-6), y.push_back(j * 10e-6), v.push_back(200e6 + 3e6 * j);
    }
  for (int k = 0; k < 400; ++k) {
    const double a = k * 0.01, r = 300e-6 + (k % 5) * 10e-6;
    x.push_back(1.5e-3 + r * std::sin(a)), y.push_back(500e-6 - r * std::cos(a)),
        v.push_back(900e6 - 1e6 * k);
  }
  ScatterPlotOptions o;
  o.title = "Chip, Al6061-T6, feed 40 µm";
  o.colorbar_label = "von Mises stress (Pa)";
  o.x_label = "x (mm)";
  o.y_label = "y (mm)";
  o.coordinate_scale = 1e3;
  const std::string path = test::output_path("scatter_chip.png");
  write_scatter_png(path, x, y, v, o);
  const PngImage img = PngImage::read_png(path);
  // The strip's bottom row holds the minimum value: the darkest viridis colour, many times over.
  EXPECT_GT(count_colour(img, colormap_color(ColorMap::kViridis, 0.0), 800), 200);
}

}  // namespace
}  // namespace sphcut::io
