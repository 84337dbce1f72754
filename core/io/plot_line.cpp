// write_line_plot_png: layout from the tick label sizes, then band, grid, clipped curves, legend.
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
using Style = PlotSeries::Style;

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  bool empty() const { return !(lo <= hi); }
};

// A polyline with a dash pattern that continues across segment joints.
class Pen {
 public:
  Pen(PngImage& img, Rgb c, double width, bool dashed, double dash_px)
      : img_(img), c_(c), w_(width), dashed_(dashed), on_(dash_px), off_(0.6 * dash_px) {}
  void segment(double x0, double y0, double x1, double y1) {
    if (!dashed_) return img_.draw_line(x0, y0, x1, y1, c_, w_);
    const double len = std::hypot(x1 - x0, y1 - y0);
    double pos = 0.0;
    while (pos < len) {
      const double left_in_phase = (drawing_ ? on_ : off_) - phase_;
      const double step = std::min(left_in_phase, len - pos);
      if (drawing_) {
        const double a = pos / len, b = (pos + step) / len;
        img_.draw_line(x0 + a * (x1 - x0), y0 + a * (y1 - y0), x0 + b * (x1 - x0), y0 + b * (y1 - y0), c_,
                       w_);
      }
      pos += step, phase_ += step;
      if (phase_ >= (drawing_ ? on_ : off_) - 1e-9) phase_ = 0.0, drawing_ = !drawing_;
    }
  }

 private:
  PngImage& img_;
  Rgb c_;
  double w_;
  bool dashed_;
  double on_, off_, phase_ = 0.0;
  bool drawing_ = true;
};

void draw_legend(PngImage& img, const Frame& f, const std::vector<PlotSeries>& series, bool markers, int s) {
  int label_w = 0, rows = 0;
  for (const auto& ser : series)
    if (!ser.label.empty()) label_w = std::max(label_w, text_width_px(ser.label, s)), ++rows;
  if (rows == 0) return;
  const int swatch = 14 * s, pad = 4 * s, row_h = (kGlyphCellHeight + 3) * s;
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
        ink += (p.r < 200 || p.g < 200 || p.b < 200);  // grid lines (228) and bands do not count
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
    const Rgb c = series_color(i);
    if (series[i].style != Style::kPoints) {
      Pen pen(img, c, 1.25 * s + 0.5, series[i].style == Style::kDashed, 4.0 * s);
      pen.segment(x0 + pad, ly, x0 + pad + swatch, ly);
    }
    if (markers || series[i].style == Style::kPoints)
      img.fill_circle(x0 + pad + swatch * 0.5, ly, 1.5 * s + 1, c);
    img.draw_text(x0 + pad + swatch + 3 * s, ty, series[i].label, {30, 30, 30}, s);
    ++row;
  }
}

// Ticks for one axis from the data range and the user's limits and step.
Ticks axis_ticks(Range r, bool log, double lim_lo, double lim_hi, double step, int target,
                 const char* lo_name, const char* hi_name, const char* step_name) {
  if (!std::isnan(lim_lo)) require_finite(lo_name, lim_lo);
  if (!std::isnan(lim_hi)) require_finite(hi_name, lim_hi);
  if (log && !std::isnan(lim_lo) && !(lim_lo > 0))
    throw InvalidArgument(lo_name, "must be > 0 on a log axis");
  if (log && !std::isnan(lim_hi) && !(lim_hi > 0))
    throw InvalidArgument(hi_name, "must be > 0 on a log axis");
  if (!std::isnan(step)) require_positive(step_name, step);
  const bool fixed = !std::isnan(lim_lo) || !std::isnan(lim_hi);
  if (!std::isnan(lim_lo)) r.lo = lim_lo;
  if (!std::isnan(lim_hi)) r.hi = lim_hi;
  if (fixed && !(r.hi > r.lo)) throw InvalidArgument(hi_name, "must be greater than the lower limit");
  if (log) {
    Ticks t = log_ticks(r.lo, r.hi);
    if (fixed) {  // keep the user's limits exactly, and only the ticks inside them
      Ticks inside;
      inside.lo = r.lo, inside.hi = r.hi;
      for (std::size_t i = 0; i < t.values.size(); ++i)
        if (t.values[i] >= r.lo * (1 - 1e-12) && t.values[i] <= r.hi * (1 + 1e-12))
          inside.values.push_back(t.values[i]), inside.labels.push_back(t.labels[i]);
      return inside;
    }
    return t;
  }
  return std::isnan(step) ? linear_ticks(r.lo, r.hi, target, !fixed)
                          : linear_ticks_with_step(r.lo, r.hi, step, !fixed);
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
  const Ticks xt =
      axis_ticks(xr, o.log_x, o.x_min, o.x_max, o.x_tick_step, 7, "x_min", "x_max", "x_tick_step");
  const Ticks yt =
      axis_ticks(yr, o.log_y, o.y_min, o.y_max, o.y_tick_step, 6, "y_min", "y_max", "y_tick_step");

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
  if (xm.usable(o.shade_x_min) && xm.usable(o.shade_x_max)) {
    const double a =
        std::clamp(xm.to_px(std::min(o.shade_x_min, o.shade_x_max)), 1.0 * f.left, 1.0 * f.right);
    const double b =
        std::clamp(xm.to_px(std::max(o.shade_x_min, o.shade_x_max)), 1.0 * f.left, 1.0 * f.right);
    img.fill_rect(static_cast<int>(std::lround(a)), f.top, static_cast<int>(std::lround(b)), f.bottom,
                  {232, 240, 250});
  }
  detail::draw_axes(img, f, xt, xm, yt, ym, s);

  const double line_w = 1.25 * s + 0.5, marker_r = 1.5 * s + 1;
  // Clip a little outside the box so that points on automatic (nice) bounds keep their whole marker;
  // along an axis with user limits, data beyond them is cut at the box.
  const int bleed = static_cast<int>(std::ceil(marker_r)) + 1;
  const int bx = std::isnan(o.x_min) && std::isnan(o.x_max) ? bleed : 0;
  const int by = std::isnan(o.y_min) && std::isnan(o.y_max) ? bleed : 0;
  img.set_clip(f.left - bx, f.top - by, f.right + bx, f.bottom + by);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& ser = series[i];
    const Rgb c = series_color(i);
    const bool dots = o.markers || ser.style == Style::kPoints;
    if (ser.style != Style::kPoints) {
      Pen pen(img, c, line_w, ser.style == Style::kDashed, 6.0 * s);
      bool have_prev = false;
      double px_prev = 0, py_prev = 0;
      for (std::size_t k = 0; k < ser.x.size(); ++k) {
        if (!xm.usable(ser.x[k]) || !ym.usable(ser.y[k])) {
          have_prev = false;  // a gap in the data is a gap in the curve
          continue;
        }
        const double px = xm.to_px(ser.x[k]), py = ym.to_px(ser.y[k]);
        if (have_prev)
          pen.segment(px_prev, py_prev, px, py);
        else if (!dots)
          img.fill_circle(px, py, 0.5 * line_w, c);  // a lone point stays visible
        px_prev = px, py_prev = py, have_prev = true;
      }
    }
    if (dots)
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
