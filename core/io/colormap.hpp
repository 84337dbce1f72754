#pragma once
// Colour maps for scalar fields (scatter plots, colour bars) and a qualitative palette for line series.
#include <cstddef>

#include "core/io/png_image.hpp"

namespace sphcut::io {

/// Perceptually uniform viridis (default) or the classic rainbow jet.
enum class ColorMap { kViridis, kJet };

/// Colour of normalised value t in [0, 1] (clamped; NaN gives mid grey).
Rgb colormap_color(ColorMap map, double t);

/// Distinct colour for line series `index` (cycles through 10 hues).
Rgb series_color(std::size_t index);

}  // namespace sphcut::io
