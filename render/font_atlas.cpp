#include "render/font_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <stdexcept>
#include <unordered_map>

namespace chutesim::render {

struct FontAtlas::Faces {
  FT_Library library = nullptr;
  FT_Face face[2] = {nullptr, nullptr};
  int current_size[2] = {0, 0};
  std::unordered_map<std::uint64_t, Glyph> glyphs;

  FT_Face select(FontStyle style, int pixel_size) {
    const int i = style == FontStyle::kBold ? 1 : 0;
    if (current_size[i] != pixel_size) {
      FT_Set_Pixel_Sizes(face[i], 0, static_cast<FT_UInt>(pixel_size));
      current_size[i] = pixel_size;
    }
    return face[i];
  }
};

namespace {

std::uint64_t glyphKey(FontStyle style, int pixel_size, char32_t cp) {
  return (static_cast<std::uint64_t>(style == FontStyle::kBold) << 48) |
         (static_cast<std::uint64_t>(pixel_size & 0xffff) << 32) | static_cast<std::uint64_t>(cp);
}

}  // namespace

FontAtlas::FontAtlas(const std::string& regular_path, const std::string& bold_path)
    : m_faces(std::make_unique<Faces>()) {
  if (FT_Init_FreeType(&m_faces->library) != 0) throw std::runtime_error("cannot initialise FreeType");
  const std::string paths[2] = {regular_path, bold_path};
  for (int i = 0; i < 2; ++i) {
    if (FT_New_Face(m_faces->library, paths[i].c_str(), 0, &m_faces->face[i]) != 0) {
      m_faces->face[i] = nullptr;
      const std::string which = paths[i];
      if (m_faces->face[0]) FT_Done_Face(m_faces->face[0]);
      FT_Done_FreeType(m_faces->library);
      m_faces->library = nullptr;
      throw std::runtime_error("cannot load font '" + which + "': missing or not a font file FreeType can read");
    }
  }
  reset();
}

FontAtlas::~FontAtlas() {
  if (m_faces->library) {
    for (FT_Face f : m_faces->face) {
      if (f) FT_Done_Face(f);
    }
    FT_Done_FreeType(m_faces->library);
  }
}

// Empties the atlas, keeping a 4x4 fully covered block at the corner for solid quads.
void FontAtlas::reset() {
  m_pixels.assign(static_cast<std::size_t>(kSize) * kSize, 0);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) m_pixels[static_cast<std::size_t>(y) * kSize + x] = 255;
  }
  m_faces->glyphs.clear();
  m_shelf_x = 6;
  m_shelf_y = 0;
  m_shelf_h = 6;
  m_dirty = true;
}

const Glyph& FontAtlas::glyph(FontStyle style, int pixel_size, char32_t cp) {
  const std::uint64_t key = glyphKey(style, pixel_size, cp);
  if (auto it = m_faces->glyphs.find(key); it != m_faces->glyphs.end()) return it->second;

  FT_Face face = m_faces->select(style, pixel_size);
  Glyph g;
  if (FT_Load_Char(face, cp, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.width = static_cast<int>(bm.width);
    g.height = static_cast<int>(bm.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    // Shelf packing with a 1 px gap; a full atlas starts over (glyphs are re-rasterised on demand).
    if (m_shelf_x + g.width + 1 > kSize) {
      m_shelf_x = 0;
      m_shelf_y += m_shelf_h + 1;
      m_shelf_h = 0;
    }
    if (m_shelf_y + g.height + 1 > kSize) {
      reset();
      return glyph(style, pixel_size, cp);
    }
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        m_pixels[static_cast<std::size_t>(m_shelf_y + y) * kSize + static_cast<std::size_t>(m_shelf_x + x)] =
            bm.buffer[y * bm.pitch + x];
      }
    }
    const float s = 1.0f / kSize;
    g.u0 = static_cast<float>(m_shelf_x) * s;
    g.v0 = static_cast<float>(m_shelf_y) * s;
    g.u1 = static_cast<float>(m_shelf_x + g.width) * s;
    g.v1 = static_cast<float>(m_shelf_y + g.height) * s;
    m_shelf_x += g.width + 1;
    if (g.height > m_shelf_h) m_shelf_h = g.height;
    m_dirty = true;
  }
  return m_faces->glyphs.emplace(key, g).first->second;
}

int FontAtlas::ascender(FontStyle style, int pixel_size) {
  FT_Face face = m_faces->select(style, pixel_size);
  return static_cast<int>((face->size->metrics.ascender + 32) >> 6);
}

int FontAtlas::lineHeight(FontStyle style, int pixel_size) {
  FT_Face face = m_faces->select(style, pixel_size);
  return static_cast<int>((face->size->metrics.height + 32) >> 6);
}

int FontAtlas::textWidth(FontStyle style, int pixel_size, const std::string& utf8) {
  int w = 0;
  for (char32_t cp : decodeUtf8(utf8)) w += glyph(style, pixel_size, cp).advance;
  return w;
}

std::u32string decodeUtf8(const std::string& utf8) {
  std::u32string out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (extra < 0 || i + static_cast<std::size_t>(extra) >= utf8.size() + (extra == 0 ? 1 : 0)) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1f) : extra == 2 ? (c & 0x0f) : (c & 0x07);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
      if ((cc >> 6) != 0x2) ok = false;
      cp = (cp << 6) | (cc & 0x3f);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

}  // namespace chutesim::render
