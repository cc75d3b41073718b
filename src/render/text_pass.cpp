#include "render/text_pass.hpp"

#include <algorithm>

namespace myofem::render {

namespace {

const Eigen::Vector3f ink(0.08f, 0.09f, 0.11f);
const Eigen::Vector3f paper(1.0f, 1.0f, 1.0f);
constexpr float paper_opacity = 0.6f;

}  // namespace

void draw_text_lines(const std::vector<std::string>& lines, const OverlayLayout& layout, TextRasterizer& text,
                     Canvas& canvas) {
  if (lines.empty()) return;
  const int size = layout.font_px;
  int widest = 0;
  for (const std::string& line : lines) widest = std::max(widest, text.width(line, size));
  const int pad = std::max(1, size / 3);
  const int top = layout.first_baseline - text.ascent(size) - pad;
  const int bottom = layout.first_baseline + layout.line_step * static_cast<int>(lines.size() - 1) + text.descent(size) + pad;
  canvas.fill({layout.text_x - pad, top, widest + 2 * pad, bottom - top}, paper, paper_opacity);
  int baseline = layout.first_baseline;
  for (const std::string& line : lines) {
    text.draw(canvas, layout.text_x, baseline, line, size, ink);
    baseline += layout.line_step;
  }
}

}  // namespace myofem::render
