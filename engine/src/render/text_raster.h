// docksim render — text rasterised with FreeType from a TrueType font file (DejaVu Sans from
// Debian's fonts-dejavu-core, found at configure time: DOCKSIM_FONT_FILE). The ONLY code in docksim
// that includes FreeType headers; the bitmaps it returns are plain bytes.
//
// Text is UTF-8, laid out on one line left to right with the font's advances and kerning; a
// character the font lacks draws the font's missing-glyph box. Glyphs are rendered once per
// (character, pixel size) and kept, so a Renderer drawing many frames loads the font once and
// rasterises each glyph once. Deterministic: FreeType's grey-scale rasteriser, no hinting.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace docksim::render_detail {

// Coverage of a line of text: width x height bytes (0..255), top row first. The text's
// baseline is `ascent` rows below the top.
struct TextBitmap {
  int width = 0, height = 0;  // [px]
  int ascent = 0;             // [px] top row to baseline
  std::vector<std::uint8_t> coverage;
};

class TextRaster {
 public:
  // Loads the font file. Throws std::runtime_error naming the file (and the Debian package
  // fonts-dejavu-core) if FreeType cannot open it.
  explicit TextRaster(const std::string& font_file);
  ~TextRaster();
  TextRaster(const TextRaster&) = delete;
  TextRaster& operator=(const TextRaster&) = delete;

  // The line's bitmap at a font size of `pixel_size` px (the em height; 4..512).
  TextBitmap rasterize(std::string_view utf8, int pixel_size);
  // [px] advance width of the line, without rasterising.
  int measure(std::string_view utf8, int pixel_size);
  // [px] ascent and descent (>= 0) of the font at this size: every line's box.
  int ascent(int pixel_size);
  int descent(int pixel_size);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The font docksim was configured with (DOCKSIM_FONT_FILE).
const char* default_font_file();

}  // namespace docksim::render_detail
