#pragma once
// The angular window of one elementary edge's sweep in a Z-map step (zmap_model.cpp): a fast
// atan2 for the step decision, sines and cosines by the addition theorem, the window's bounding
// box and its two edge half-planes that clip each Z-map row. Header-only so the cell loop inlines it.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace sphcut::milling::sweep_window {
constexpr double kTwoPi = 2 * std::numbers::pi;

// atan2 to ~2e-6 rad (a least-squares odd polynomial for atan on [0, 1]): the step decision only
// needs a small fraction of a degree, and libm's atan2 dominated the run time.
inline double fast_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double big = std::max(ax, ay), small = std::min(ax, ay);
  // At the origin a = 0 / tiny = 0, and the result 0 as before (without a branch).
  const double a = small / std::max(big, std::numeric_limits<double>::min()), a2 = a * a;
  double r =
      a *
      (0.9999798339484715 +
       a2 * (-0.3326554813701591 +
             a2 * (0.19367030833244997 +
                   a2 * (-0.11665109828927842 + a2 * (0.05282346972220337 + a2 * -0.011770493286501453)))));
  if (ay > ax) r = 0.5 * std::numbers::pi - r;
  if (x < 0) r = std::numbers::pi - r;
  return y < 0 ? -r : r;
}

// std::ceil is not one instruction on baseline x86-64; the angles here are far inside int range.
inline int ceil_int(double v) {
  const int i = static_cast<int>(v);
  return i + (v > i ? 1 : 0);
}

struct Box {
  double x_lo, x_hi, y_lo, y_hi;
};

// sin and cos of an angle offset, precomputed per element so that the per-step angles come from
// one sin/cos per flute by the addition theorem (libm trig dominated the per-element work).
struct Rotation {
  double s = 0, c = 1;
  explicit Rotation(double a = 0) : s(std::sin(a)), c(std::cos(a)) {}
  Rotation(double sin_a, double cos_a) : s(sin_a), c(cos_a) {}
  Rotation operator+(const Rotation& o) const { return {s * o.c + c * o.s, c * o.c - s * o.s}; }
};

// Bounding box of the annular sector r in [r0, r1], angle in [a_lo, a_hi] (clockwise from +y:
// x = r sin a, y = r cos a), given the sines and cosines of its end angles.
inline Box sector_box(double r0, double r1, double a_lo, double a_hi, const Rotation& lo, const Rotation& hi) {
  Box b{std::min({r0 * lo.s, r0 * hi.s, r1 * lo.s, r1 * hi.s}),
        std::max({r0 * lo.s, r0 * hi.s, r1 * lo.s, r1 * hi.s}),
        std::min({r0 * lo.c, r0 * hi.c, r1 * lo.c, r1 * hi.c}),
        std::max({r0 * lo.c, r0 * hi.c, r1 * lo.c, r1 * hi.c})};
  // Extreme points of the outer arc inside the window (a = 0: +y, pi/2: +x, pi: -y, 3 pi/2: -x).
  const int q0 = ceil_int(a_lo / (0.5 * std::numbers::pi));
  for (int q = q0; q * 0.5 * std::numbers::pi <= a_hi && q < q0 + 4; ++q) {
    switch (((q % 4) + 4) % 4) {
      case 0:
        b.y_hi = std::max(b.y_hi, r1);
        break;
      case 1:
        b.x_hi = std::max(b.x_hi, r1);
        break;
      case 2:
        b.y_lo = std::min(b.y_lo, -r1);
        break;
      default:
        b.x_lo = std::min(b.x_lo, -r1);
        break;
    }
  }
  return b;
}

// The angular window [a_lo, a_hi] (narrower than pi) as two half-planes through the tool axis:
// a point (dx, dy) lies in it when dx cos(a_lo) - dy sin(a_lo) >= 0 and dy sin(a_hi) - dx cos(a_hi)
// >= 0. Along a row (dy fixed) each is a bound on dx, so the row's cells in the window form one
// interval: no visits to the rest of the window's bounding box (~30 % of the visits).
// The edges are widened by kEdgeMarginRad, above fast_atan2's error: the step rule decides with
// fast_atan2, so a cell it puts just inside the window must not be clipped away (with no helix the
// window is exactly one step wide).
constexpr double kEdgeMarginRad = 1e-5;
struct Wedge {
  double c_lo, s_lo, c_hi, s_hi, t_lo = 0, t_hi = 0;
  bool usable;
  Wedge(const Rotation& lo, const Rotation& hi, double width_rad)
      : usable(width_rad < 0.5 * std::numbers::pi) {
    static const Rotation widen_lo(-kEdgeMarginRad), widen_hi(kEdgeMarginRad);
    const Rotation lo_w = lo + widen_lo, hi_w = hi + widen_hi;
    c_lo = lo_w.c;
    s_lo = lo_w.s;
    c_hi = hi_w.c;
    s_hi = hi_w.s;
    if (std::abs(c_lo) > 1e-9) t_lo = s_lo / c_lo;
    if (std::abs(c_hi) > 1e-9) t_hi = s_hi / c_hi;
  }
  /// Narrows [x_lo, x_hi] (dx, mm) to row dy's part of the window, with a margin of rounding;
  /// false when the row misses it.
  bool clip_row(double dy, double& x_lo, double& x_hi) const {
    if (!usable) return true;
    constexpr double kMargin = 1e-9;
    if (std::abs(c_lo) > 1e-9) {
      const double edge = dy * t_lo;
      if (c_lo > 0)
        x_lo = std::max(x_lo, edge - kMargin);
      else
        x_hi = std::min(x_hi, edge + kMargin);
    } else if (dy * s_lo > kMargin) {
      return false;
    }
    if (std::abs(c_hi) > 1e-9) {
      const double edge = dy * t_hi;
      if (c_hi > 0)
        x_hi = std::min(x_hi, edge + kMargin);
      else
        x_lo = std::max(x_lo, edge - kMargin);
    } else if (dy * s_hi < -kMargin) {
      return false;
    }
    return x_lo <= x_hi;
  }
};

}  // namespace sphcut::milling::sweep_window
