#pragma once
// Glyphs rasterised by FreeType on first use into one 8-bit coverage atlas (what the HUD's text
// quads sample). CPU side only: the HUD uploads pixels() whenever dirty() says they changed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace chutesim::render {

enum class FontStyle { kRegular, kBold };

// The Debian fonts-dejavu-core files; RendererAssets can name others.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDefaultBoldFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct Glyph {
  int width = 0, height = 0;      // bitmap size, px
  int left = 0, top = 0;          // bitmap offset from the pen: right, and up from the baseline, px
  int advance = 0;                // pen advance, px
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates (v down)
};

class FontAtlas {
 public:
  static constexpr int kSize = 1024;  // atlas edge, px

  // Opens both faces; a missing or unreadable font is a std::runtime_error naming its file.
  FontAtlas(const std::string& regular_path, const std::string& bold_path);
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  // The glyph of code point `cp` at `pixel_size` (rasterised now if new).
  const Glyph& glyph(FontStyle style, int pixel_size, char32_t cp);
  // Ascender (above the baseline) and line height at `pixel_size`, px.
  int ascender(FontStyle style, int pixel_size);
  int lineHeight(FontStyle style, int pixel_size);
  // Pen advance of a UTF-8 string, px.
  int textWidth(FontStyle style, int pixel_size, const std::string& utf8);

  // A texel area that is fully covered, for solid quads drawn with the same texture.
  float solidU() const { return 2.0f / kSize; }
  float solidV() const { return 2.0f / kSize; }

  const std::vector<std::uint8_t>& pixels() const { return m_pixels; }
  bool dirty() const { return m_dirty; }
  void clearDirty() { m_dirty = false; }

 private:
  struct Faces;
  std::unique_ptr<Faces> m_faces;
  std::vector<std::uint8_t> m_pixels;  // kSize * kSize coverage, row 0 at v = 0
  bool m_dirty = true;
  int m_shelf_x = 0, m_shelf_y = 0, m_shelf_h = 0;  // shelf packing cursor
  void reset();
};

// Decodes UTF-8 to code points (an invalid byte becomes U+FFFD).
std::u32string decodeUtf8(const std::string& utf8);

}  // namespace chutesim::render
