// write_line_plot_png: layout from the tick label sizes, then grid, clipped curves, legend.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/io/bitmap_font.hpp"
#include "core/io/plot.hpp"
#include "core/io/plot_frame.hpp"

namespace sphcut::io {
namespace {

using detail::AxisMap;
using detail::Frame;

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return !(lo <= hi); }
};

void draw_legend(PngImage& img, const Frame& f, const std::vector<PlotSeries>& series, bool markers, int s) {
  int label_w = 0, rows = 0;
  for (const auto& ser : series)
    if (!ser.label.empty()) label_w = std::max(label_w, text_width_px(ser.label, s)), ++rows;
  if (rows == 0) return;
  const int swatch = 12 * s, pad = 4 * s, row_h = (kGlyphCellHeight + 3) * s;
  const int w = pad + swatch + 3 * s + label_w + pad, h = pad + rows * row_h;
  // Put the box in the corner where it hides the fewest curve pixels (already drawn, non-white).
  const int m = 6 * s;
  const int cand[4][2] = {{f.right - m - w, f.top + m},
                          {f.left + m, f.top + m},
                          {f.right - m - w, f.bottom - m - h},
                          {f.left + m, f.bottom - m - h}};
  int x0 = cand[0][0], y0 = cand[0][1];
  long best = -1;
  for (const auto& c : cand) {
    long ink = 0;
    for (int y = std::max(c[1], 0); y < std::min(c[1] + h, img.height()); ++y)
      for (int x = std::max(c[0], 0); x < std::min(c[0] + w, img.width()); ++x) {
        const Rgb p = img.pixel(x, y);
        ink += (p.r < 200 || p.g < 200 || p.b < 200);  // grid lines (228) do not count
      }
    if (best < 0 || ink < best) best = ink, x0 = c[0], y0 = c[1];
  }
  img.fill_rect(x0, y0, x0 + w, y0 + h, kWhite);
  img.draw_rect(x0, y0, x0 + w, y0 + h, {160, 160, 160});
  int row = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (series[i].label.empty()) continue;
    const int ty = y0 + pad + row * row_h;
    const double ly = ty + kGlyphCapHeight * s * 0.5;
    img.draw_line(x0 + pad, ly, x0 + pad + swatch, ly, series_color(i), 1.25 * s + 0.5);
    if (markers) img.fill_circle(x0 + pad + swatch * 0.5, ly, 1.5 * s + 1, series_color(i));
    img.draw_text(x0 + pad + swatch + 3 * s, ty, series[i].label, {30, 30, 30}, s);
    ++row;
  }
}

}  // namespace

void write_line_plot_png(const std::string& path, const std::vector<PlotSeries>& series,
                         const LinePlotOptions& o) {
  require_in_range("width_px", o.width_px, 200, 20000);
  require_in_range("height_px", o.height_px, 200, 20000);
  Range xr, yr;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& ser = series[i];
    if (ser.x.size() != ser.y.size())
      throw InvalidArgument("series[" + std::to_string(i) + "].y",
                            "must have as many values as x (" + std::to_string(ser.x.size()) + "), has " +
                                std::to_string(ser.y.size()));
    for (std::size_t k = 0; k < ser.x.size(); ++k) {
      const bool okx = std::isfinite(ser.x[k]) && (!o.log_x || ser.x[k] > 0);
      const bool oky = std::isfinite(ser.y[k]) && (!o.log_y || ser.y[k] > 0);
      if (okx && oky) xr.add(ser.x[k]), yr.add(ser.y[k]);
    }
  }
  if (xr.empty()) xr = o.log_x ? Range{1, 10} : Range{0, 1};
  if (yr.empty()) yr = o.log_y ? Range{1, 10} : Range{0, 1};
  const Ticks xt = o.log_x ? log_ticks(xr.lo, xr.hi) : linear_ticks(xr.lo, xr.hi, 7);
  const Ticks yt = o.log_y ? log_ticks(yr.lo, yr.hi) : linear_ticks(yr.lo, yr.hi, 6);

  const int s = detail::text_scale_for(o.width_px, o.height_px);
  const int tick = 3 * s + 2, gap = 2 * s, cell = kGlyphCellHeight * s;
  Frame f{};
  f.left =
      4 * s + (o.y_label.empty() ? 0 : cell + 4 * s) + detail::max_label_width(yt, s) + gap + tick + 2 * s;
  f.top = o.title.empty() ? 8 * s : (kGlyphCellHeight + 3) * (s + 1) + 6 * s;
  f.right = o.width_px - std::max(8 * s, detail::max_label_width(xt, s) / 2 + 4 * s);
  f.bottom = o.height_px - (tick + gap + cell + (o.x_label.empty() ? 0 : 4 * s + cell) + 4 * s);
  if (f.right - f.left < 40 || f.bottom - f.top < 40)
    throw InvalidArgument("width_px", "image too small for its labels; use at least 400 x 300");

  const AxisMap xm{xt.lo, xt.hi, o.log_x, static_cast<double>(f.left), static_cast<double>(f.right)};
  const AxisMap ym{yt.lo, yt.hi, o.log_y, static_cast<double>(f.bottom), static_cast<double>(f.top)};
  PngImage img(o.width_px, o.height_px);
  detail::draw_axes(img, f, xt, xm, yt, ym, s);

  const double line_w = 1.25 * s + 0.5, marker_r = 1.5 * s + 1;
  // Clip a little outside the box so that points on the nice bounds keep their whole marker.
  const int bleed = static_cast<int>(std::ceil(o.markers ? marker_r : 0.5 * line_w)) + 1;
  img.set_clip(f.left - bleed, f.top - bleed, f.right + bleed, f.bottom + bleed);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& ser = series[i];
    const Rgb c = series_color(i);
    bool have_prev = false;
    double px_prev = 0, py_prev = 0;
    for (std::size_t k = 0; k < ser.x.size(); ++k) {
      if (!xm.usable(ser.x[k]) || !ym.usable(ser.y[k])) {
        have_prev = false;  // a gap in the data is a gap in the curve
        continue;
      }
      const double px = xm.to_px(ser.x[k]), py = ym.to_px(ser.y[k]);
      if (have_prev)
        img.draw_line(px_prev, py_prev, px, py, c, line_w);
      else if (ser.x.size() == 1 || !o.markers)
        img.fill_circle(px, py, 0.5 * line_w, c);
      px_prev = px, py_prev = py, have_prev = true;
    }
    if (o.markers)
      for (std::size_t k = 0; k < ser.x.size(); ++k)
        if (xm.usable(ser.x[k]) && ym.usable(ser.y[k]))
          img.fill_circle(xm.to_px(ser.x[k]), ym.to_px(ser.y[k]), marker_r, c);
  }
  img.clear_clip();
  draw_legend(img, f, series, o.markers, s);
  detail::draw_titles(img, f, o.title, o.x_label, o.y_label, 4 * s, s);
  img.write_png(path);
}

}  // namespace sphcut::io
