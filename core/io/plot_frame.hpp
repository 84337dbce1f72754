#pragma once
// Internal to the plot writers: mapping data to pixels and drawing the shared axes furniture.
#include <string>

#include "core/io/axis_ticks.hpp"
#include "core/io/png_image.hpp"

namespace sphcut::io::detail {

/// Maps an axis range [lo, hi] (linear or log10) onto pixels [px_lo, px_hi] (px_hi < px_lo for y).
struct AxisMap {
  double lo, hi;
  bool log;
  double px_lo, px_hi;
  double to_px(double v) const;
  bool usable(double v) const;  ///< finite, and > 0 on a log axis
};

/// Plot area in pixels: x in [left, right), y in [top, bottom).
struct Frame {
  int left, top, right, bottom;
};

/// Text scale that keeps labels legible for an image of this size (1 under 450 px, then ~1 per 350 px).
int text_scale_for(int width_px, int height_px);

/// Width in pixels of the widest label.
int max_label_width(const Ticks& t, int scale);

/// Light grid, black box, tick marks and tick labels on the left and bottom edges.
void draw_axes(PngImage& img, const Frame& f, const Ticks& xt, const AxisMap& xm, const Ticks& yt,
               const AxisMap& ym, int scale);

/// Title centred above the frame, x label centred below the tick labels, y label rotated at `y_label_x`.
void draw_titles(PngImage& img, const Frame& f, const std::string& title, const std::string& x_label,
                 const std::string& y_label, int y_label_x, int scale);

}  // namespace sphcut::io::detail
