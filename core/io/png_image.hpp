#pragma once
// An RGB raster canvas with anti-aliased drawing primitives and bitmap text, saved through libpng.
// Coordinates are in pixels, origin at the top-left corner, y pointing down; a pixel (i, j) covers
// [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
#include <cstdint>
#include <string>
#include <vector>

namespace sphcut::io {

/// An opaque 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};

/// Linear mix of two colours: t = 0 gives `a`, t = 1 gives `b` (t clamped to [0, 1]).
Rgb mix(Rgb a, Rgb b, double t);

class PngImage {
 public:
  /// A canvas filled with `background`. Throws InvalidArgument("width_px"/"height_px") unless 1..20000.
  PngImage(int width_px, int height_px, Rgb background = kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Colour at pixel (x, y); throws std::out_of_range outside the canvas.
  Rgb pixel(int x, int y) const;
  /// Sets a pixel; silently ignores pixels outside the canvas or the clip rectangle.
  void set_pixel(int x, int y, Rgb c);
  /// Blends `c` over a pixel with opacity `alpha` in [0, 1]; ignores pixels outside canvas or clip.
  void blend_pixel(int x, int y, Rgb c, double alpha);

  /// Restricts all drawing to pixels x0 <= x < x1, y0 <= y < y1 (intersected with the canvas).
  void set_clip(int x0, int y0, int x1, int y1);
  /// Drawing may touch the whole canvas again.
  void clear_clip();

  /// Fills pixels x0 <= x < x1, y0 <= y < y1.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// One-pixel outline of the rectangle whose corner pixels are (x0, y0) and (x1 - 1, y1 - 1).
  void draw_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// Anti-aliased straight line of `width_px` (> 0) between two points, round caps.
  void draw_line(double x0, double y0, double x1, double y1, Rgb c, double width_px = 2.0);
  /// Anti-aliased filled disc of radius `radius_px` (> 0) centred at (cx, cy).
  void fill_circle(double cx, double cy, double radius_px, Rgb c);

  /// Bitmap text, left edge at x, top of the capitals at y_top, glyphs enlarged by integer `scale`.
  void draw_text(int x, int y_top, const std::string& text, Rgb c, int scale = 1);
  /// Text rotated 90° counter-clockwise (reads bottom to top): starts at (x_left, y_bottom) and runs up;
  /// the capitals occupy columns x_left .. x_left + 7*scale - 1.
  void draw_text_up(int x_left, int y_bottom, const std::string& text, Rgb c, int scale = 1);

  /// Writes an 8-bit RGB PNG. Throws std::runtime_error naming the path on I/O failure.
  void write_png(const std::string& path) const;
  /// Reads any PNG (converted to 8-bit RGB, alpha composited on white). Throws std::runtime_error.
  static PngImage read_png(const std::string& path);

 private:
  int width_, height_;
  int clip_x0_, clip_y0_, clip_x1_, clip_y1_;
  std::vector<std::uint8_t> rgb_;  // row-major, 3 bytes per pixel
};

}  // namespace sphcut::io
