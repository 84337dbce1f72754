#include "core/sph/quadratic_gradient.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "core/sph/kernel.hpp"

namespace sphcut::sph {

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// Smallest/largest LDLT pivot below which the quadratic fit is not trusted. A quarter-disc
// neighbourhood (plate corner) at h = 1.3 dx stays above it; two particles alone do not.
constexpr double kMinPivotRatio = 1e-4;

// Basis of the fit at offset (X, Y) = x_b - x_a, scaled by h so the moment matrix is O(1)-conditioned.
inline Vec5 basis(double X, double Y, double inv_h) {
  const double sx = X * inv_h, sy = Y * inv_h;
  Vec5 q;
  q << sx, sy, 0.5 * sx * sx, sx * sy, 0.5 * sy * sy;
  return q;
}

template <class Kernel>
std::size_t weights(const NeighbourGrid& grid, std::size_t n, const Kernel& kern, double h, double min_det,
                    const QuadraticInputs& in, double* g, int threads) {
  const double inv_h = 1.0 / h;
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : fallbacks)
  for (std::size_t a = 0; a < n; ++a) {
    double* ga = g + 10 * a;
    for (int k = 0; k < 10; ++k) ga[k] = 0.0;
    if (in.skip && in.skip[a]) {  // plain SPH: ghat = (-F)(x_b - x_a)
      ga[0] = ga[6] = h;
      continue;
    }
    IndexRange rows[3];
    grid.rows(a, rows);
    Mat5 m = Mat5::Zero();
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        const double X = in.x_m[b] - in.x_m[a], Y = in.y_m[b] - in.y_m[a];
        double w, f;
        kern.eval(std::sqrt(X * X + Y * Y), w, f);
        if (f == 0.0) continue;  // beyond the support: most of the 3x3-cell candidates
        const Vec5 q = basis(X, Y, inv_h);
        m.selfadjointView<Eigen::Lower>().rankUpdate(q, -in.volume[b] * f);
      }
    m = m.selfadjointView<Eigen::Lower>();
    const Eigen::LDLT<Mat5> ldlt(m);
    const Vec5 d = ldlt.vectorD().cwiseAbs();
    if (ldlt.info() == Eigen::Success && d.maxCoeff() > 0 && d.minCoeff() > kMinPivotRatio * d.maxCoeff()) {
      const Mat5 inv = ldlt.solve(Mat5::Identity());
      for (int k = 0; k < 5; ++k) {
        ga[k] = inv(0, k) * inv_h;
        ga[5 + k] = inv(1, k) * inv_h;
      }
      continue;
    }
    ++fallbacks;
    // Randles-Libersky from the linear block (scaled back: M = h^2 m_lin), identity if singular.
    const double mxx = m(0, 0) * h * h, mxy = m(0, 1) * h * h, myy = m(1, 1) * h * h;
    const double det = mxx * myy - mxy * mxy;
    double bxx = 1, bxy = 0, byy = 1;
    if (std::abs(det) >= min_det) {
      bxx = myy / det;
      bxy = -mxy / det;
      byy = mxx / det;
    }
    ga[0] = bxx * h;
    ga[1] = bxy * h;
    ga[5] = bxy * h;
    ga[6] = byy * h;
  }
  return fallbacks;
}

template <class Kernel>
void sums(const NeighbourGrid& grid, std::size_t n, const Kernel& kern, double h, const QuadraticInputs& in,
          const double* g, const double* sg, double* ax, double* ay, double* lxx, double* lxy, double* lyx,
          double* lyy, int threads) {
  const double inv_h = 1.0 / h;
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::size_t a = 0; a < n; ++a) {
    IndexRange rows[3];
    grid.rows(a, rows);
    Vec5 qa = Vec5::Zero(), dvx = Vec5::Zero(), dvy = Vec5::Zero();
    double fx = 0, fy = 0;  // -sum_b V_b sigma_b ghat_b(a)
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        const double X = in.x_m[b] - in.x_m[a], Y = in.y_m[b] - in.y_m[a];
        double w, f;
        kern.eval(std::sqrt(X * X + Y * Y), w, f);
        if (f == 0.0) continue;
        const double c = -in.volume[b] * f;
        const Vec5 q = basis(X, Y, inv_h);
        qa += c * q;
        dvx += (c * (in.vx[b] - in.vx[a])) * q;
        dvy += (c * (in.vy[b] - in.vy[a])) * q;
        // ghat_b(a) uses the basis at x_a - x_b: the linear part changes sign
        const double* s = sg + 10 * b;
        const double qb[5] = {-q(0), -q(1), q(2), q(3), q(4)};
        double px = 0, py = 0;
        for (int k = 0; k < 5; ++k) {
          px += s[k] * qb[k];
          py += s[5 + k] * qb[k];
        }
        fx -= c * px;
        fy -= c * py;
      }
    const double* ga = g + 10 * a;
    const double* sa = sg + 10 * a;
    double tx = 0, ty = 0, l00 = 0, l01 = 0, l10 = 0, l11 = 0;
    for (int k = 0; k < 5; ++k) {
      tx += sa[k] * qa(k);
      ty += sa[5 + k] * qa(k);
      l00 += dvx(k) * ga[k];
      l01 += dvx(k) * ga[5 + k];
      l10 += dvy(k) * ga[k];
      l11 += dvy(k) * ga[5 + k];
    }
    const double inv_rho = 1.0 / in.rho[a];
    ax[a] += (tx + fx) * inv_rho;
    ay[a] += (ty + fy) * inv_rho;
    lxx[a] = l00;
    lxy[a] = l01;
    lyx[a] = l10;
    lyy[a] = l11;
  }
}

template <class Kernel>
std::size_t run(const NeighbourGrid& grid, std::size_t n, const Kernel& kern, double h, double min_det,
                const QuadraticInputs& in, double* ax, double* ay, double* lxx, double* lxy, double* lyx,
                double* lyy, QuadraticScratch& s, int threads) {
  s.g.resize(10 * n);
  s.sg.resize(10 * n);
  const std::size_t fallbacks = weights(grid, n, kern, h, min_det, in, s.g.data(), threads);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t a = 0; a < n; ++a) {  // sigma_a G_a, sigma = t rho^2
    const double r2 = in.rho[a] * in.rho[a];
    const double sxx = in.txx[a] * r2, sxy = in.txy[a] * r2, syy = in.tyy[a] * r2;
    const double* ga = &s.g[10 * a];
    double* sa = &s.sg[10 * a];
    for (int k = 0; k < 5; ++k) {
      sa[k] = sxx * ga[k] + sxy * ga[5 + k];
      sa[5 + k] = sxy * ga[k] + syy * ga[5 + k];
    }
  }
  sums(grid, n, kern, h, in, s.g.data(), s.sg.data(), ax, ay, lxx, lxy, lyx, lyy, threads);
  return fallbacks;
}

}  // namespace

std::vector<Eigen::Vector2d> quadratic_gradient(const ParticleSet& p, const std::vector<double>& f, double h_m,
                                                KernelKind kernel, std::size_t* fallbacks) {
  const std::size_t n = p.size();
  NeighbourGrid grid;
  grid.build(p.x_m.data(), p.y_m.data(), n, 2.0 * h_m);
  const auto& order = grid.order();
  std::vector<double> x(n), y(n), vol(n), fs(n), g(10 * n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = p.x_m[order[k]];
    y[k] = p.y_m[order[k]];
    vol[k] = p.mass_kg_per_m[order[k]] / p.rho_kg_per_m3[order[k]];
    fs[k] = f[order[k]];
  }
  const QuadraticInputs in{x.data(), y.data(), nullptr, nullptr, vol.data(), nullptr, nullptr, nullptr, nullptr, nullptr};
  const WendlandC2Kernel wendland(h_m);
  const CubicSplineKernel spline(h_m);
  const std::size_t nf = kernel == KernelKind::kWendlandC2 ? weights(grid, n, wendland, h_m, 1e-6, in, g.data(), 1)
                                                           : weights(grid, n, spline, h_m, 1e-6, in, g.data(), 1);
  if (fallbacks) *fallbacks = nf;
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t a = 0; a < n; ++a) {
    IndexRange rows[3];
    grid.rows(a, rows);
    Vec5 s = Vec5::Zero();
    for (const IndexRange& row : rows)
      for (std::int32_t b = row.begin; b < row.end; ++b) {
        const double X = x[b] - x[a], Y = y[b] - y[a];
        double w = 0, fk = 0;
        if (kernel == KernelKind::kWendlandC2)
          wendland.eval(std::sqrt(X * X + Y * Y), w, fk);
        else
          spline.eval(std::sqrt(X * X + Y * Y), w, fk);
        s += (-vol[b] * fk * (fs[b] - fs[a])) * basis(X, Y, 1.0 / h_m);
      }
    const double* ga = &g[10 * a];
    double gx = 0, gy = 0;
    for (int k = 0; k < 5; ++k) {
      gx += ga[k] * s(k);
      gy += ga[5 + k] * s(k);
    }
    out[order[a]] = Eigen::Vector2d(gx, gy);
  }
  return out;
}

std::size_t quadratic_stress_pass(const NeighbourGrid& grid, std::size_t n, KernelKind kernel, double h_m,
                                  double min_det, const QuadraticInputs& in, double* ax, double* ay, double* lxx,
                                  double* lxy, double* lyx, double* lyy, QuadraticScratch& scratch, int threads) {
  if (kernel == KernelKind::kWendlandC2)
    return run(grid, n, WendlandC2Kernel(h_m), h_m, min_det, in, ax, ay, lxx, lxy, lyx, lyy, scratch, threads);
  return run(grid, n, CubicSplineKernel(h_m), h_m, min_det, in, ax, ay, lxx, lxy, lyx, lyy, scratch, threads);
}

}  // namespace sphcut::sph
