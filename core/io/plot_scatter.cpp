// write_scatter_png: equal-aspect particle picture coloured by a field, with a numbered colour bar.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/io/bitmap_font.hpp"
#include "core/io/plot.hpp"
#include "core/io/plot_frame.hpp"

namespace sphcut::io {
namespace {

constexpr Rgb kInk{30, 30, 30};

struct Bounds {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  double span() const { return hi - lo; }
};

// Vertical colour bar in [x0, x0 + w) x [top, bottom) with ticks and numbers on its right.
void draw_colorbar(PngImage& img, int x0, int w, int top, int bottom, const Ticks& t, ColorMap map,
                   const std::string& label, int label_x, int s) {
  const double vlo = t.lo, vhi = t.hi;
  for (int y = top; y < bottom; ++y) {
    const double frac = 1.0 - (y + 0.5 - top) / (bottom - top);
    img.fill_rect(x0, y, x0 + w, y + 1, colormap_color(map, frac));
  }
  img.draw_rect(x0 - 1, top - 1, x0 + w + 1, bottom + 1, kInk);
  const int tick = 3 * s + 2;
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    const double frac = (t.values[i] - vlo) / (vhi - vlo);
    const int py = static_cast<int>(std::lround(bottom - frac * (bottom - top)));
    img.fill_rect(x0 + w, py, x0 + w + tick, py + 1, kInk);
    img.draw_text(x0 + w + tick + 2 * s, py - kGlyphCapHeight * s / 2, t.labels[i], kInk, s);
  }
  if (!label.empty())
    img.draw_text_up(label_x, (top + bottom) / 2 + text_width_px(label, s) / 2, label, kInk, s);
}

}  // namespace

void write_scatter_png(const std::string& path, const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<double>& value, const ScatterPlotOptions& o) {
  require_in_range("width_px", o.width_px, 200, 20000);
  require_in_range("height_px", o.height_px, 200, 20000);
  require_positive("point_radius_px", o.point_radius_px);
  require_positive("coordinate_scale", o.coordinate_scale);
  if (y.size() != x.size())
    throw InvalidArgument("y", "must have as many values as x (" + std::to_string(x.size()) + ")");
  if (value.size() != x.size())
    throw InvalidArgument("value", "must have as many values as x (" + std::to_string(x.size()) + ")");

  Bounds bx, by, bv;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    bx.add(x[i] * o.coordinate_scale), by.add(y[i] * o.coordinate_scale), bv.add(value[i]);
  }
  if (bx.empty()) bx = {0, 1}, by = {0, 1};
  // Pad so that discs at the border stay inside; a degenerate extent borrows the other one's size.
  const double extent = std::max(bx.span(), by.span());
  const double size = std::max({std::fabs(bx.lo), std::fabs(bx.hi), std::fabs(by.lo), std::fabs(by.hi)});
  const double pad =
      extent > 0.0 ? 0.03 * extent : (size > 0.0 ? 0.1 * size : 1.0);  // one point: a box around it
  bx.lo -= pad, bx.hi += pad, by.lo -= pad, by.hi += pad;
  if (bv.empty()) bv = {0, 1};
  const double vmin = std::isnan(o.value_min) ? bv.lo : o.value_min;
  const double vmax = std::isnan(o.value_max) ? bv.hi : o.value_max;
  if (!(vmax >= vmin)) throw InvalidArgument("value_max", "must be >= value_min");
  const Ticks vt = linear_ticks(vmin, vmax, 6, false);

  const Ticks xt = linear_ticks(bx.lo, bx.hi, 7, false), yt = linear_ticks(by.lo, by.hi, 6, false);
  const int s = detail::text_scale_for(o.width_px, o.height_px);
  const int tick = 3 * s + 2, gap = 2 * s, cell = kGlyphCellHeight * s;
  const int bar_w = 10 * s + 4;
  const int right_area = 10 * s + bar_w + tick + gap + detail::max_label_width(vt, s) +
                         (o.colorbar_label.empty() ? 0 : 4 * s + cell) + 4 * s;
  const int avail_left =
      4 * s + (o.y_label.empty() ? 0 : cell + 4 * s) + detail::max_label_width(yt, s) + gap + tick + 2 * s;
  const int avail_top = o.title.empty() ? 8 * s : (kGlyphCellHeight + 3) * (s + 1) + 6 * s;
  const int avail_right = o.width_px - right_area - detail::max_label_width(xt, s) / 2;
  const int avail_bottom = o.height_px - (tick + gap + cell + (o.x_label.empty() ? 0 : 4 * s + cell) + 4 * s);
  const int aw = avail_right - avail_left, ah = avail_bottom - avail_top;
  if (aw < 40 || ah < 40)
    throw InvalidArgument("width_px", "image too small for its labels; use at least 400 x 300");

  // Equal aspect: one pixel per unit in both directions, the frame centred in the free area.
  const double k = std::min(aw / bx.span(), ah / by.span());
  const int fw = std::max(1, static_cast<int>(std::lround(bx.span() * k)));
  const int fh = std::max(1, static_cast<int>(std::lround(by.span() * k)));
  detail::Frame f{};
  f.left = avail_left + (aw - fw) / 2;
  f.right = f.left + fw;
  f.top = avail_top + (ah - fh) / 2;
  f.bottom = f.top + fh;
  const detail::AxisMap xm{bx.lo, bx.hi, false, static_cast<double>(f.left), static_cast<double>(f.right)};
  const detail::AxisMap ym{by.lo, by.hi, false, static_cast<double>(f.bottom), static_cast<double>(f.top)};

  PngImage img(o.width_px, o.height_px);
  detail::draw_axes(img, f, xt, xm, yt, ym, s);
  img.set_clip(f.left, f.top, f.right, f.bottom);
  // linear_ticks widened a degenerate range; colour by the same range the bar shows.
  const double vlo = vt.lo, vspan = vt.hi - vt.lo;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    const double t = std::isfinite(value[i]) ? (value[i] - vlo) / vspan : NAN;
    img.fill_circle(xm.to_px(x[i] * o.coordinate_scale), ym.to_px(y[i] * o.coordinate_scale),
                    o.point_radius_px, colormap_color(o.colormap, t));
  }
  img.clear_clip();
  img.draw_rect(f.left - 1, f.top - 1, f.right + 1, f.bottom + 1, kInk);
  const int bar_x = o.width_px - right_area + 10 * s;
  // The bar follows the frame, but never shrinks below 60 % of the free height (flat workpieces).
  const int bar_h = std::max(fh, static_cast<int>(0.6 * ah));
  const int bar_top = std::clamp((f.top + f.bottom - bar_h) / 2, avail_top, avail_bottom - bar_h);
  draw_colorbar(img, bar_x, bar_w, bar_top, bar_top + bar_h, vt, o.colormap, o.colorbar_label,
                o.width_px - 4 * s - cell, s);
  detail::draw_titles(img, f, o.title, o.x_label, o.y_label, 4 * s, s);
  img.write_png(path);
}

}  // namespace sphcut::io
