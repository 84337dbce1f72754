#include "core/sph/cutting/chip_measurement.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace sphcut::sph {
namespace {
// Buckets points on a grid of cell size `cell` for radius queries.
struct PointGrid {
  double cell;
  std::unordered_map<long long, std::vector<int>> cells;
  static long long key(long ix, long iy) { return (static_cast<long long>(ix) << 32) ^ (iy & 0xffffffffLL); }
  PointGrid(const std::vector<Eigen::Vector2d>& p, double c) : cell(c) {
    for (int i = 0; i < int(p.size()); ++i)
      cells[key(long(std::floor(p[i].x() / c)), long(std::floor(p[i].y() / c)))].push_back(i);
  }
  template <class F> void near(const Eigen::Vector2d& q, int reach, F&& f) const {
    const long ix = long(std::floor(q.x() / cell)), iy = long(std::floor(q.y() / cell));
    for (long a = ix - reach; a <= ix + reach; ++a)
      for (long b = iy - reach; b <= iy + reach; ++b) {
        const auto it = cells.find(key(a, b));
        if (it != cells.end()) for (int j : it->second) f(j);
      }
  }
};
}  // namespace

ChipMeasurement measure_chip(const ParticleSet& ps, const ToolProfile& tool, const SceneLayout& s,
                             const Eigen::Vector2d& origin, const RecentChip& recent) {
  ChipMeasurement m;
  const double h = s.feed_m, dx = s.dx_m;
  // Chip: workpiece material above the uncut surface.
  std::vector<Eigen::Vector2d> p;
  std::vector<double> eps;
  std::vector<bool> cut_recently;
  const std::vector<double>* x0 = recent.initial_x_m_of_id;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece) || ps.y_m[i] <= 0.5 * dx) continue;
    p.emplace_back(ps.x_m[i], ps.y_m[i]);
    eps.push_back(ps.eps_p[i]);
    const auto id = std::size_t(ps.id[i]);
    cut_recently.push_back(x0 && id < x0->size() && (*x0)[id] <= origin.x() + recent.travel_m);
  }
  m.chip_particles = p.size();
  if (p.size() < 8) return m;
  const PointGrid grid(p, 1.5 * dx);

  // Arc length along the chip: shortest path through the particle graph (links < 1.6 dx) from
  // the chip root (chip particles within 1.5 dx of the uncut surface).
  const int n = int(p.size());
  std::vector<double> s_along(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int i = 0; i < n; ++i)
    if (p[i].y() < 1.5 * dx && p[i].x() > origin.x() - 4 * h) s_along[i] = 0, queue.push({0.0, i});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > s_along[i]) continue;
    grid.near(p[i], 1, [&](int j) {
      const double l = (p[j] - p[i]).norm();
      if (l < 1.6 * dx && d + l < s_along[j]) s_along[j] = d + l, queue.push({d + l, j});
    });
  }

  // Local flow direction: the arc-length gradient (least squares over neighbours); thickness at
  // a particle: the contiguous run of chip particles on the line through it across the flow.
  std::vector<double> probe_s, probe_t, probe_e;
  double recent_sum = 0;
  std::size_t recent_probes = 0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(s_along[i]) || p[i].y() < h) continue;  // still in the shear zone
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    grid.near(p[i], 2, [&](int j) {
      const Eigen::Vector2d r = p[j] - p[i];
      if (j == i || r.norm() > 3 * dx || !std::isfinite(s_along[j])) return;
      a += r * r.transpose();
      b += r * (s_along[j] - s_along[i]);
    });
    if (std::abs(a.determinant()) < 1e-6 * std::pow(dx, 4)) continue;
    const double det = a.determinant();
    Eigen::Vector2d d((a(1, 1) * b.x() - a(0, 1) * b.y()) / det, (a(0, 0) * b.y() - a(1, 0) * b.x()) / det);
    if (!(d.norm() > 0)) continue;
    d.normalize();
    const Eigen::Vector2d nrm(-d.y(), d.x());
    std::vector<double> w;
    const int reach = int(std::ceil(8 * h / grid.cell));
    grid.near(p[i], reach, [&](int j) {
      const Eigen::Vector2d r = p[j] - p[i];
      if (std::abs(r.dot(d)) <= 0.75 * dx) w.push_back(r.dot(nrm));
    });
    std::sort(w.begin(), w.end());
    const auto zero = std::lower_bound(w.begin(), w.end(), -1e-15) - w.begin();
    std::size_t lo = std::size_t(std::min<long>(zero, long(w.size()) - 1)), hi = lo;
    while (lo > 0 && w[lo] - w[lo - 1] < 2.2 * dx) --lo;
    while (hi + 1 < w.size() && w[hi + 1] - w[hi] < 2.2 * dx) ++hi;
    probe_s.push_back(s_along[i]);
    probe_t.push_back(w[hi] - w[lo] + dx);
    probe_e.push_back(eps[i]);
    if (cut_recently[i]) recent_sum += probe_t.back(), ++recent_probes;
  }
  if (recent_probes >= 8) m.recent_thickness_m = recent_sum / double(recent_probes);
  if (probe_t.size() < 4) return m;
  // Profile along the chip: mean thickness per arc-length slice.
  const double slice = std::max(2 * dx, 0.25 * h);
  const double s_max = *std::max_element(probe_s.begin(), probe_s.end());
  const int slices = std::max(1, int(std::ceil(s_max / slice)));
  std::vector<double> sum(slices, 0), cnt(slices, 0);
  std::vector<std::vector<double>> strain(slices);
  for (std::size_t k = 0; k < probe_s.size(); ++k) {
    const int b = std::min(slices - 1, int(probe_s[k] / slice));
    sum[b] += probe_t[k], cnt[b] += 1;
    strain[b].push_back(probe_e[k]);
  }
  for (int b = 0; b < slices; ++b) {
    if (cnt[b] == 0) continue;
    m.profile.u_m.push_back((b + 0.5) * slice);
    m.profile.thickness_m.push_back(sum[b] / cnt[b]);
    m.profile.eps_p.push_back(median(std::move(strain[b])));
  }
  m.profile.particles = probe_t.size();
  std::vector<double> sorted = m.profile.thickness_m;
  std::sort(sorted.begin(), sorted.end());
  double total = 0;
  for (double t : sorted) total += t;
  m.profile.mean_m = total / sorted.size();
  m.profile.peak_m = sorted[std::size_t(0.9 * (sorted.size() - 1))];
  m.profile.valley_m = sorted[std::size_t(0.1 * (sorted.size() - 1))];
  m.thickness_m = m.profile.mean_m;
  m.peak_m = m.profile.peak_m;
  m.valley_m = m.profile.valley_m;
  m.chip_ratio = h / m.thickness_m;
  const auto seg = analyse_segments(m.profile);
  // The last feed of arc length is the chip tip, formed as the tool entered (measured: strain
  // 0.39-0.83 in its last slice against 0.92-2.78 along the rest, 9 of 10 chips, README section 7).
  const auto bands = analyse_shear_bands(m.profile, h);
  const auto recurrence = analyse_band_recurrence(m.profile, h);
  m.segmentation_degree = seg.degree;
  m.thickness_segmented = seg.segmented;
  m.bands_periodic = recurrence.segmented;
  m.shear_band_strain_contrast = bands.strain_contrast;
  m.chip_type = chip_type(seg, bands, recurrence);
  // The bands' spacing when they recur (the segments' own boundaries), else the thickness's period:
  // on the Ti6Al4V chips of session 18 the bands recurred every 200-260 um while the thickness's
  // best sinusoid, three slices per period, fitted 450-1090 um.
  m.segment_pitch_m = m.chip_type != "segmented" ? 0 : recurrence.segmented ? recurrence.pitch_m : seg.pitch_m;
  return m;
}

ChipFlow measure_chip_flow(const ParticleSet& ps, const ToolProfile& tool, const SceneLayout& s,
                           const Eigen::Vector2d& origin, double speed, double rho0) {
  ChipFlow f;
  const double h = s.feed_m, dx = s.dx_m;
  const Eigen::Vector2d up = tool.rake_direction();
  // The uncut surface (world y = 0) lies at tool-frame height h; the band is [h, 2h] above it.
  const double u_lo = 2 * h, u_hi = 3 * h;
  double w_sum = 0, wv_sum = 0, d_min = std::numeric_limits<double>::infinity(), d_max = -d_min;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != static_cast<std::uint8_t>(ParticleKind::kWorkpiece)) continue;
    const Eigen::Vector2d p(ps.x_m[i] - origin.x(), ps.y_m[i] - origin.y());
    const double u = p.dot(up), d = tool.rake_plane_distance_m(p);
    if (u < u_lo || u >= u_hi || d < -dx || d > 5 * h) continue;
    const Eigen::Vector2d v_rel(ps.vx_m_per_s[i] + speed, ps.vy_m_per_s[i]);  // tool moves at (-V, 0)
    const double w = ps.mass_kg_per_m[i];
    w_sum += w;
    wv_sum += w * ps.rho_kg_per_m3[i] / rho0 * v_rel.dot(up);
    d_min = std::min(d_min, d), d_max = std::max(d_max, d);
    ++f.particles;
  }
  if (f.particles == 0) return f;
  f.speed_ratio = wv_sum / w_sum / speed;
  f.band_thickness_m = d_max - d_min + dx;
  return f;
}

}  // namespace sphcut::sph
