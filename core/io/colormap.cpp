#include "core/io/colormap.hpp"

#include <array>
#include <cmath>

namespace sphcut::io {
namespace {

// Viridis sampled at t = 0, 1/8, ..., 1; linear interpolation between samples is visually exact enough.
constexpr std::array<Rgb, 9> kViridis{{{68, 1, 84},
                                       {71, 44, 122},
                                       {59, 82, 139},
                                       {44, 114, 142},
                                       {33, 145, 140},
                                       {39, 173, 129},
                                       {94, 201, 98},
                                       {170, 220, 50},
                                       {253, 231, 37}}};

// Jet: dark blue, blue, cyan, yellow, red, dark red at t = 0, 1/8, 3/8, 5/8, 7/8, 1.
constexpr std::array<double, 6> kJetT{0.0, 0.125, 0.375, 0.625, 0.875, 1.0};
constexpr std::array<Rgb, 6> kJet{
    {{0, 0, 143}, {0, 0, 255}, {0, 255, 255}, {255, 255, 0}, {255, 0, 0}, {128, 0, 0}}};

constexpr std::array<Rgb, 10> kSeries{{{31, 119, 180},
                                       {255, 127, 14},
                                       {44, 160, 44},
                                       {214, 39, 40},
                                       {148, 103, 189},
                                       {140, 86, 75},
                                       {227, 119, 194},
                                       {127, 127, 127},
                                       {188, 189, 34},
                                       {23, 190, 207}}};

}  // namespace

Rgb colormap_color(ColorMap map, double t) {
  if (std::isnan(t)) return {128, 128, 128};
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  if (map == ColorMap::kViridis) {
    const double s = t * (kViridis.size() - 1);
    const auto i = static_cast<std::size_t>(std::min(s, static_cast<double>(kViridis.size() - 2)));
    return mix(kViridis[i], kViridis[i + 1], s - static_cast<double>(i));
  }
  std::size_t i = 0;
  while (i + 2 < kJetT.size() && t > kJetT[i + 1]) ++i;
  return mix(kJet[i], kJet[i + 1], (t - kJetT[i]) / (kJetT[i + 1] - kJetT[i]));
}

Rgb series_color(std::size_t index) { return kSeries[index % kSeries.size()]; }

}  // namespace sphcut::io
