#pragma once
// A compact, self-drawn 5x7 bitmap font (printable ASCII plus ° and µ) for plot text.
// Glyph cells are 5 columns by 9 rows: rows 0-6 hold capitals and digits, rows 7-8 descenders.
#include <cstdint>
#include <string>
#include <vector>

namespace sphcut::io {

/// Width of one glyph in font pixels (before scaling).
inline constexpr int kGlyphWidth = 5;
/// Horizontal advance per character in font pixels (glyph plus one column of spacing).
inline constexpr int kGlyphAdvance = 6;
/// Cap height in font pixels (rows 0-6); the baseline is under row 6.
inline constexpr int kGlyphCapHeight = 7;
/// Total cell height in font pixels including descender rows.
inline constexpr int kGlyphCellHeight = 9;

/// One glyph as 9 rows of 5-bit masks; bit 4 is the left-most column.
struct Glyph {
  std::uint8_t rows[kGlyphCellHeight];
};

/// Decodes UTF-8 into code points; unknown bytes become '?'. Only ASCII, U+00B0 (°) and U+00B5 (µ)
/// have glyphs; other code points are drawn as '?'.
std::vector<char32_t> decode_utf8(const std::string& text);

/// The glyph of a code point; code points without one return the glyph of '?'.
const Glyph& glyph_for(char32_t code_point);

/// Width in output pixels of `text` drawn at integer `scale` (>= 1).
int text_width_px(const std::string& text, int scale);

}  // namespace sphcut::io
