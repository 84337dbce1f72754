#include "core/io/plot_frame.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/bitmap_font.hpp"

namespace sphcut::io::detail {
namespace {
constexpr Rgb kGrid{228, 228, 228};
constexpr Rgb kInk{30, 30, 30};
}  // namespace

double AxisMap::to_px(double v) const {
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  const double u = log ? std::log10(v) : v;
  return px_lo + (u - a) / (b - a) * (px_hi - px_lo);
}

bool AxisMap::usable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }

int text_scale_for(int width_px, int height_px) {
  const int m = std::min(width_px, height_px);
  return m < 450 ? 1 : std::max(2, m / 350);  // 1000 x 600 -> 2, 2000 x 1200 -> 3
}

int max_label_width(const Ticks& t, int scale) {
  int w = 0;
  for (const auto& s : t.labels) w = std::max(w, text_width_px(s, scale));
  return w;
}

void draw_axes(PngImage& img, const Frame& f, const Ticks& xt, const AxisMap& xm, const Ticks& yt,
               const AxisMap& ym, int scale) {
  const int tick = 3 * scale + 2, gap = 2 * scale;
  for (std::size_t i = 0; i < xt.values.size(); ++i) {
    const int px = static_cast<int>(std::lround(xm.to_px(xt.values[i])));
    if (px < f.left - 1 || px > f.right) continue;
    img.fill_rect(px, f.top, px + 1, f.bottom, kGrid);
    img.fill_rect(px, f.bottom, px + 1, f.bottom + tick, kInk);
    const int w = text_width_px(xt.labels[i], scale);
    img.draw_text(px - w / 2, f.bottom + tick + gap, xt.labels[i], kInk, scale);
  }
  for (std::size_t i = 0; i < yt.values.size(); ++i) {
    const int py = static_cast<int>(std::lround(ym.to_px(yt.values[i])));
    if (py < f.top - 1 || py > f.bottom) continue;
    img.fill_rect(f.left, py, f.right, py + 1, kGrid);
    img.fill_rect(f.left - tick, py, f.left, py + 1, kInk);
    const int w = text_width_px(yt.labels[i], scale);
    img.draw_text(f.left - tick - gap - w, py - kGlyphCapHeight * scale / 2, yt.labels[i], kInk, scale);
  }
  img.draw_rect(f.left - 1, f.top - 1, f.right + 1, f.bottom + 1, kInk);
}

void draw_titles(PngImage& img, const Frame& f, const std::string& title, const std::string& x_label,
                 const std::string& y_label, int y_label_x, int scale) {
  const int cx = (f.left + f.right) / 2;
  if (!title.empty()) {
    const int ts = scale + 1;
    img.draw_text(cx - text_width_px(title, ts) / 2, std::max(2, f.top - (kGlyphCellHeight + 3) * ts), title,
                  kInk, ts);
  }
  if (!x_label.empty()) {
    const int y = f.bottom + (3 * scale + 2) + 2 * scale + kGlyphCellHeight * scale + 4 * scale;
    img.draw_text(cx - text_width_px(x_label, scale) / 2, y, x_label, kInk, scale);
  }
  if (!y_label.empty()) {
    const int cy = (f.top + f.bottom) / 2;
    img.draw_text_up(y_label_x, cy + text_width_px(y_label, scale) / 2, y_label, kInk, scale);
  }
}

}  // namespace sphcut::io::detail
