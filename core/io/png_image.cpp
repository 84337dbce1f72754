#include "core/io/png_image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/io/bitmap_font.hpp"

namespace sphcut::io {

Rgb mix(Rgb a, Rgb b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto m = [t](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(u + (static_cast<double>(v) - u) * t));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

PngImage::PngImage(int width_px, int height_px, Rgb background) : width_(width_px), height_(height_px) {
  require_in_range("width_px", width_px, 1, 20000);
  require_in_range("height_px", height_px, 1, 20000);
  clear_clip();
  rgb_.resize(static_cast<std::size_t>(width_) * height_ * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
}

Rgb PngImage::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw std::out_of_range("PngImage::pixel outside canvas");
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void PngImage::set_pixel(int x, int y, Rgb c) {
  if (x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  rgb_[i] = c.r;
  rgb_[i + 1] = c.g;
  rgb_[i + 2] = c.b;
}

void PngImage::blend_pixel(int x, int y, Rgb c, double alpha) {
  if (alpha <= 0.0 || x < clip_x0_ || y < clip_y0_ || x >= clip_x1_ || y >= clip_y1_) return;
  if (alpha >= 1.0) return set_pixel(x, y, c);
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  const Rgb mixed = mix({rgb_[i], rgb_[i + 1], rgb_[i + 2]}, c, alpha);
  rgb_[i] = mixed.r;
  rgb_[i + 1] = mixed.g;
  rgb_[i + 2] = mixed.b;
}

void PngImage::set_clip(int x0, int y0, int x1, int y1) {
  clip_x0_ = std::clamp(x0, 0, width_);
  clip_y0_ = std::clamp(y0, 0, height_);
  clip_x1_ = std::clamp(x1, clip_x0_, width_);
  clip_y1_ = std::clamp(y1, clip_y0_, height_);
}

void PngImage::clear_clip() { set_clip(0, 0, width_, height_); }

void PngImage::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(y0, clip_y0_); y < std::min(y1, clip_y1_); ++y)
    for (int x = std::max(x0, clip_x0_); x < std::min(x1, clip_x1_); ++x) set_pixel(x, y, c);
}

void PngImage::draw_rect(int x0, int y0, int x1, int y1, Rgb c) {
  fill_rect(x0, y0, x1, y0 + 1, c);
  fill_rect(x0, y1 - 1, x1, y1, c);
  fill_rect(x0, y0, x0 + 1, y1, c);
  fill_rect(x1 - 1, y0, x1, y1, c);
}

void PngImage::draw_line(double x0, double y0, double x1, double y1, Rgb c, double width_px) {
  if (!(width_px > 0.0) || !std::isfinite(x0 + y0 + x1 + y1)) return;
  const double hw = 0.5 * width_px;
  // Coverage from the distance of each pixel centre to the segment: a cheap, artefact-free AA.
  const int ix0 = std::max(clip_x0_, static_cast<int>(std::floor(std::min(x0, x1) - hw - 1)));
  const int ix1 = std::min(clip_x1_ - 1, static_cast<int>(std::ceil(std::max(x0, x1) + hw + 1)));
  const int iy0 = std::max(clip_y0_, static_cast<int>(std::floor(std::min(y0, y1) - hw - 1)));
  const int iy1 = std::min(clip_y1_ - 1, static_cast<int>(std::ceil(std::max(y0, y1) + hw + 1)));
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = iy0; y <= iy1; ++y) {
    for (int x = ix0; x <= ix1; ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0.0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      blend_pixel(x, y, c, std::clamp(hw + 0.5 - d, 0.0, 1.0));
    }
  }
}

void PngImage::fill_circle(double cx, double cy, double radius_px, Rgb c) {
  if (!(radius_px > 0.0) || !std::isfinite(cx + cy)) return;
  const int ix0 = std::max(clip_x0_, static_cast<int>(std::floor(cx - radius_px - 1)));
  const int ix1 = std::min(clip_x1_ - 1, static_cast<int>(std::ceil(cx + radius_px + 1)));
  const int iy0 = std::max(clip_y0_, static_cast<int>(std::floor(cy - radius_px - 1)));
  const int iy1 = std::min(clip_y1_ - 1, static_cast<int>(std::ceil(cy + radius_px + 1)));
  for (int y = iy0; y <= iy1; ++y)
    for (int x = ix0; x <= ix1; ++x)
      blend_pixel(x, y, c, std::clamp(radius_px + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy), 0.0, 1.0));
}

void PngImage::draw_text(int x, int y_top, const std::string& text, Rgb c, int scale) {
  scale = std::max(scale, 1);
  int pen = x;
  for (char32_t cp : decode_utf8(text)) {
    const Glyph& g = glyph_for(cp);
    for (int row = 0; row < kGlyphCellHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col)
        if (g.rows[row] & (1u << (kGlyphWidth - 1 - col)))
          fill_rect(pen + col * scale, y_top + row * scale, pen + (col + 1) * scale,
                    y_top + (row + 1) * scale, c);
    pen += kGlyphAdvance * scale;
  }
}

void PngImage::draw_text_up(int x_left, int y_bottom, const std::string& text, Rgb c, int scale) {
  scale = std::max(scale, 1);
  int pen = y_bottom;  // glyph columns run upwards, glyph rows run rightwards
  for (char32_t cp : decode_utf8(text)) {
    const Glyph& g = glyph_for(cp);
    for (int row = 0; row < kGlyphCellHeight; ++row)
      for (int col = 0; col < kGlyphWidth; ++col)
        if (g.rows[row] & (1u << (kGlyphWidth - 1 - col)))
          fill_rect(x_left + row * scale, pen - (col + 1) * scale, x_left + (row + 1) * scale,
                    pen - col * scale, c);
    pen -= kGlyphAdvance * scale;
  }
}

void PngImage::write_png(const std::string& path) const {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width_);
  img.height = static_cast<png_uint_32>(height_);
  img.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&img, path.c_str(), 0, rgb_.data(), width_ * 3, nullptr)) {
    const std::string why = img.message;
    png_image_free(&img);
    throw std::runtime_error("cannot write PNG '" + path + "': " + why);
  }
}

PngImage PngImage::read_png(const std::string& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw std::runtime_error("cannot read PNG '" + path + "': " + img.message);
  img.format = PNG_FORMAT_RGB;
  PngImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  png_color white{255, 255, 255};
  if (!png_image_finish_read(&img, &white, out.rgb_.data(), out.width_ * 3, nullptr)) {
    const std::string why = img.message;
    png_image_free(&img);
    throw std::runtime_error("cannot decode PNG '" + path + "': " + why);
  }
  return out;
}

}  // namespace sphcut::io
