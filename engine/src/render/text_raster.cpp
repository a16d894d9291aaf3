// docksim render — FreeType text. See text_raster.h.
#include "text_raster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace docksim::render_detail {

const char* default_font_file() { return DOCKSIM_FONT_FILE; }

namespace {

// UTF-8 to code points; a malformed or truncated sequence becomes U+FFFD, one byte at a time.
std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    bool ok = n >= 0 && i + std::size_t(n) < s.size();
    char32_t cp = n <= 0 ? c : c & (0x3F >> n);
    for (int k = 1; ok && k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      ok = (d >> 6) == 2;
      cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(ok ? cp : char32_t(0xFFFD));
    i += ok ? std::size_t(n) + 1 : 1;
  }
  return out;
}

struct Glyph {
  int left = 0, top = 0;  // [px] bitmap offset from the pen position (top: above the baseline)
  int width = 0, rows = 0;
  long advance_26_6 = 0;  // [1/64 px]
  unsigned index = 0;     // glyph index (kerning)
  std::vector<std::uint8_t> bitmap;
};

}  // namespace

struct TextRaster::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = -1;  // pixel size set on the face
  std::map<std::pair<char32_t, int>, Glyph> glyphs;

  void set_size(int px) {
    if (px == size) return;
    if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(px)) != 0)
      throw std::runtime_error("render: FreeType cannot set the font size " + std::to_string(px) + " px");
    size = px;
  }
  const Glyph& glyph(char32_t cp, int px) {
    const auto key = std::pair{cp, px};
    if (auto it = glyphs.find(key); it != glyphs.end()) return it->second;
    set_size(px);
    Glyph g;
    g.index = FT_Get_Char_Index(face, FT_ULong(cp));
    if (FT_Load_Glyph(face, g.index, FT_LOAD_RENDER | FT_LOAD_NO_HINTING) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.width = int(slot->bitmap.width);
      g.rows = int(slot->bitmap.rows);
      g.advance_26_6 = slot->advance.x;
      g.bitmap.resize(std::size_t(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r)
        std::copy_n(slot->bitmap.buffer + std::ptrdiff_t(r) * slot->bitmap.pitch, g.width,
                    g.bitmap.begin() + std::ptrdiff_t(r) * g.width);
    }
    return glyphs.emplace(key, std::move(g)).first->second;
  }
  long kerning(unsigned a, unsigned b) {
    if (!FT_HAS_KERNING(face) || a == 0 || b == 0) return 0;
    FT_Vector k;
    return FT_Get_Kerning(face, a, b, FT_KERNING_UNSCALED, &k) == 0
               ? long(std::lround(double(k.x) * size * 64.0 / face->units_per_EM))
               : 0;
  }
};

TextRaster::TextRaster(const std::string& font_file) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("render: FreeType did not initialise");
  if (FT_New_Face(impl_->library, font_file.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error("render: cannot load the font " + font_file +
                             " (Debian package fonts-dejavu-core; tools/install-deps.sh installs it)");
  }
}

TextRaster::~TextRaster() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->library) FT_Done_FreeType(impl_->library);
}

int TextRaster::ascent(int px) {
  impl_->set_size(std::clamp(px, 4, 512));
  return int(std::ceil(impl_->face->size->metrics.ascender / 64.0));
}

int TextRaster::descent(int px) {
  impl_->set_size(std::clamp(px, 4, 512));
  return int(std::ceil(-impl_->face->size->metrics.descender / 64.0));
}

int TextRaster::measure(std::string_view utf8, int px) {
  px = std::clamp(px, 4, 512);
  long pen = 0;
  unsigned prev = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const Glyph& g = impl_->glyph(cp, px);
    impl_->set_size(px);
    pen += impl_->kerning(prev, g.index) + g.advance_26_6;
    prev = g.index;
  }
  return int((pen + 63) / 64);
}

TextBitmap TextRaster::rasterize(std::string_view utf8, int px) {
  px = std::clamp(px, 4, 512);
  TextBitmap out;
  out.ascent = ascent(px);
  out.height = out.ascent + descent(px);
  out.width = std::max(1, measure(utf8, px) + 2);
  out.coverage.assign(std::size_t(out.width) * out.height, 0);
  long pen = 64;  // one pixel of room on the left
  unsigned prev = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const Glyph& g = impl_->glyph(cp, px);
    impl_->set_size(px);
    pen += impl_->kerning(prev, g.index);
    const int x0 = int(pen / 64) + g.left, y0 = out.ascent - g.top;
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.width; ++c) {
        const int x = x0 + c, y = y0 + r;
        if (x < 0 || y < 0 || x >= out.width || y >= out.height) continue;
        std::uint8_t& dst = out.coverage[std::size_t(y) * out.width + x];
        dst = std::max(dst, g.bitmap[std::size_t(r) * g.width + c]);
      }
    pen += g.advance_26_6;
    prev = g.index;
  }
  return out;
}

}  // namespace docksim::render_detail
