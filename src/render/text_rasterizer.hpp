#pragma once
/// @file text_rasterizer.hpp
/// Text drawn into an RgbImage with FreeType: glyphs rasterised (8-bit
/// antialiased coverage) from an outline font at any pixel size, cached,
/// and blended through a Canvas. The default font is the one CMake found at
/// build time (DejaVu Sans from Debian's fonts-dejavu-core); no glyph is
/// typed into the code.

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/canvas.hpp"

namespace myofem::render {

/// The font file found at build time.
const std::string& default_font_file();

class TextRasterizer {
 public:
  /// Opens the font. Throws RenderError naming the file when FreeType cannot.
  explicit TextRasterizer(const std::string& font_file = default_font_file());
  ~TextRasterizer();
  TextRasterizer(TextRasterizer&&) noexcept;
  TextRasterizer& operator=(TextRasterizer&&) noexcept;
  TextRasterizer(const TextRasterizer&) = delete;
  TextRasterizer& operator=(const TextRasterizer&) = delete;

  /// The advance width of `text` (UTF-8) at `pixel_size`, pixels.
  int width(const std::string& text, int pixel_size);
  /// Pixels above the baseline of the font's tallest letters at `pixel_size`.
  int ascent(int pixel_size);
  /// Pixels below the baseline of its deepest descenders.
  int descent(int pixel_size);

  /// Draws `text` (UTF-8; a byte sequence that is not UTF-8 draws as '?')
  /// with its baseline at row `baseline`, starting at column `x`.
  /// @param[in] color display RGB in [0, 1]
  void draw(Canvas& canvas, int x, int baseline, const std::string& text, int pixel_size,
            const Eigen::Vector3f& color, float opacity = 1.0f);

 private:
  struct Glyph {
    int width = 0, rows = 0;  ///< bitmap size, pixels
    int left = 0, top = 0;    ///< bitmap origin from the pen position (top: above the baseline)
    int advance = 0;          ///< pixels
    std::vector<std::uint8_t> coverage;  ///< rows x width, 0..255
  };
  const Glyph& glyph(char32_t code, int pixel_size);

  struct FreeType;
  std::unique_ptr<FreeType> m_freetype;
  std::map<std::pair<int, char32_t>, Glyph> m_glyphs;
};

/// The code points of a UTF-8 string (a malformed sequence becomes '?').
std::u32string decode_utf8(const std::string& text);

}  // namespace myofem::render
