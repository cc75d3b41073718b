#include "render/text_rasterizer.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>

#include "render/render_error.hpp"

namespace myofem::render {

const std::string& default_font_file() {
  static const std::string file = MYOFEM_FONT_FILE;
  return file;
}

std::u32string decode_utf8(const std::string& text) {
  std::u32string codes;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    char32_t code = length == 1 ? lead : length == 2 ? lead & 0x1F : length == 3 ? lead & 0x0F : lead & 0x07;
    bool valid = length > 0 && i + length <= text.size();
    for (int k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next >> 6) == 0x2;
      code = (code << 6) | (next & 0x3F);
    }
    codes.push_back(valid ? code : U'?');
    i += valid ? length : 1;
  }
  return codes;
}

// the library and the face, freed in reverse order
struct TextRasterizer::FreeType {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int pixel_size = 0;  // the size the face is set to
  ~FreeType() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
  void set_size(int size) {
    if (size == pixel_size) return;
    if (FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size)) != 0)
      throw RenderError("FreeType: cannot set the font to " + std::to_string(size) + " pixels");
    pixel_size = size;
  }
};

TextRasterizer::TextRasterizer(const std::string& font_file) : m_freetype(std::make_unique<FreeType>()) {
  if (FT_Init_FreeType(&m_freetype->library) != 0) throw RenderError("FreeType: cannot initialise the library");
  if (FT_New_Face(m_freetype->library, font_file.c_str(), 0, &m_freetype->face) != 0)
    throw RenderError("FreeType: cannot open the font " + font_file);
}

TextRasterizer::~TextRasterizer() = default;
TextRasterizer::TextRasterizer(TextRasterizer&&) noexcept = default;
TextRasterizer& TextRasterizer::operator=(TextRasterizer&&) noexcept = default;

const TextRasterizer::Glyph& TextRasterizer::glyph(char32_t code, int pixel_size) {
  const auto key = std::make_pair(pixel_size, code);
  if (const auto found = m_glyphs.find(key); found != m_glyphs.end()) return found->second;
  m_freetype->set_size(pixel_size);
  FT_Face face = m_freetype->face;
  Glyph glyph;
  FT_UInt index = FT_Get_Char_Index(face, code);
  if (index == 0) index = FT_Get_Char_Index(face, U'?');
  if (FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) == 0 && FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) == 0) {
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    glyph.width = static_cast<int>(bitmap.width);
    glyph.rows = static_cast<int>(bitmap.rows);
    glyph.left = face->glyph->bitmap_left;
    glyph.top = face->glyph->bitmap_top;
    glyph.advance = static_cast<int>(std::lround(face->glyph->advance.x / 64.0));
    glyph.coverage.resize(static_cast<std::size_t>(glyph.width) * glyph.rows);
    for (int row = 0; row < glyph.rows; ++row)
      for (int column = 0; column < glyph.width; ++column)
        glyph.coverage[static_cast<std::size_t>(row) * glyph.width + column] =
            bitmap.buffer[row * bitmap.pitch + column];
  }
  return m_glyphs.emplace(key, std::move(glyph)).first->second;
}

int TextRasterizer::width(const std::string& text, int pixel_size) {
  int total = 0;
  for (char32_t code : decode_utf8(text)) total += glyph(code, pixel_size).advance;
  return total;
}

int TextRasterizer::ascent(int pixel_size) {
  m_freetype->set_size(pixel_size);
  return static_cast<int>(std::lround(m_freetype->face->size->metrics.ascender / 64.0));
}

int TextRasterizer::descent(int pixel_size) {
  m_freetype->set_size(pixel_size);
  return static_cast<int>(std::lround(-m_freetype->face->size->metrics.descender / 64.0));
}

void TextRasterizer::draw(Canvas& canvas, int x, int baseline, const std::string& text, int pixel_size,
                          const Eigen::Vector3f& color, float opacity) {
  int pen = x;
  for (char32_t code : decode_utf8(text)) {
    const Glyph& g = glyph(code, pixel_size);
    for (int row = 0; row < g.rows; ++row)
      for (int column = 0; column < g.width; ++column) {
        const std::uint8_t coverage = g.coverage[static_cast<std::size_t>(row) * g.width + column];
        if (coverage > 0)
          canvas.blend(pen + g.left + column, baseline - g.top + row, color, opacity * (coverage / 255.0f));
      }
    pen += g.advance;
  }
}

}  // namespace myofem::render
