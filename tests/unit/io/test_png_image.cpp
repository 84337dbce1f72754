// PngImage: drawing primitives put ink where geometry says, and PNG files round-trip through libpng.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/io/bitmap_font.hpp"
#include "core/io/png_image.hpp"
#include "io_test_paths.hpp"

namespace sphcut::io {
namespace {

constexpr Rgb kRed{255, 0, 0};

TEST(PngImage, RejectsBadSizeNamingTheField) {
  try {
    PngImage img(0, 10);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "width_px");
  }
}

TEST(PngImage, HorizontalLineCoversItsWidthOnly) {
  PngImage img(40, 20);
  img.draw_line(5.0, 10.0, 35.0, 10.0, kRed, 2.0);  // covers rows 9 and 10 fully
  EXPECT_EQ(img.pixel(20, 9), kRed);
  EXPECT_EQ(img.pixel(20, 10), kRed);
  EXPECT_EQ(img.pixel(20, 7), kWhite);
  EXPECT_EQ(img.pixel(20, 12), kWhite);
  EXPECT_EQ(img.pixel(38, 10), kWhite);  // beyond the round cap
}

TEST(PngImage, DiagonalLineIsAntiAliased) {
  PngImage img(40, 40);
  img.draw_line(2.0, 3.0, 37.0, 30.0, kBlack, 2.0);
  int partial = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      const Rgb p = img.pixel(x, y);
      if (p.r > 0 && p.r < 255) ++partial;
    }
  EXPECT_GT(partial, 20);  // edge pixels get intermediate grey
}

TEST(PngImage, FilledCircleAreaMatchesPiRSquared) {
  PngImage img(60, 60);
  const double r = 20.0;
  img.fill_circle(30.0, 30.0, r, kBlack);
  double ink = 0.0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 60; ++x) ink += 1.0 - img.pixel(x, y).r / 255.0;
  EXPECT_NEAR(ink, 3.14159265 * r * r, 0.01 * 3.14159265 * r * r);
  EXPECT_EQ(img.pixel(30, 30), kBlack);
  EXPECT_EQ(img.pixel(2, 2), kWhite);
}

TEST(PngImage, ClipRectangleBlocksDrawing) {
  PngImage img(20, 20);
  img.set_clip(0, 0, 10, 20);
  img.fill_rect(0, 0, 20, 20, kRed);
  EXPECT_EQ(img.pixel(9, 5), kRed);
  EXPECT_EQ(img.pixel(10, 5), kWhite);
}

TEST(PngImage, TextDrawsGlyphBitsAtScale) {
  PngImage img(40, 30);
  img.draw_text(2, 3, "L", kBlack, 2);  // 'L': left column all rows, bottom row full
  EXPECT_EQ(img.pixel(2, 3), kBlack);
  EXPECT_EQ(img.pixel(3, 16), kBlack);          // row 6, col 0 at scale 2
  EXPECT_EQ(img.pixel(2 + 9, 3 + 12), kBlack);  // row 6, col 4
  EXPECT_EQ(img.pixel(2 + 9, 3), kWhite);       // row 0, col 4 is empty
  EXPECT_EQ(text_width_px("L", 2), 10);
  EXPECT_EQ(text_width_px("20°", 1), 17);  // UTF-8 degree sign counts as one glyph
}

TEST(PngImage, VerticalTextRunsUpwards) {
  PngImage img(30, 40);
  img.draw_text_up(5, 35, "L", kBlack, 1);
  // 'L' row 6 (its foot) becomes column 5+6 spanning glyph columns 0..4 -> y 34..30.
  EXPECT_EQ(img.pixel(11, 34), kBlack);
  EXPECT_EQ(img.pixel(11, 30), kBlack);
  EXPECT_EQ(img.pixel(5, 34), kBlack);  // glyph column 0, row 0
  EXPECT_EQ(img.pixel(5, 30), kWhite);  // glyph column 4, row 0 empty
}

TEST(PngImage, WriteAndReadBackExactly) {
  PngImage img(31, 17, {10, 20, 30});
  img.fill_rect(3, 4, 9, 8, {200, 100, 50});
  const std::string path = test::output_path("roundtrip.png");
  img.write_png(path);
  const PngImage back = PngImage::read_png(path);
  ASSERT_EQ(back.width(), 31);
  ASSERT_EQ(back.height(), 17);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 31; ++x) ASSERT_EQ(back.pixel(x, y), img.pixel(x, y)) << x << "," << y;
}

TEST(PngImage, WriteToMissingDirectoryThrowsWithPath) {
  PngImage img(4, 4);
  try {
    img.write_png("/nonexistent-dir/x.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
}

TEST(BitmapFont, DecodesUtf8AndFallsBack) {
  const auto cps = decode_utf8("a\xC2\xB0\xC2\xB5\xE2\x82\xAC");
  ASSERT_EQ(cps.size(), 4u);
  EXPECT_EQ(cps[1], U'\u00B0');
  EXPECT_EQ(cps[2], U'\u00B5');
  // The euro sign has no glyph: drawn as '?'.
  const Glyph& euro = glyph_for(cps[3]);
  const Glyph& q = glyph_for(U'?');
  for (int r = 0; r < kGlyphCellHeight; ++r) EXPECT_EQ(euro.rows[r], q.rows[r]);
}

TEST(BitmapFont, EveryPrintableAsciiHasInkExceptSpace) {
  for (char32_t c = 33; c <= 126; ++c) {
    const Glyph& g = glyph_for(c);
    int ink = 0;
    for (int r = 0; r < kGlyphCellHeight; ++r) ink += g.rows[r];
    EXPECT_GT(ink, 0) << static_cast<char>(c);
  }
}

}  // namespace
}  // namespace sphcut::io
