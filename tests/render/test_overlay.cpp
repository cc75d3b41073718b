// What is drawn over a frame and beside it, on the CPU: the colour maps at
// their published ends and monotone in lightness; the overlay's layout
// inside the image at every size; text drawn by FreeType (ink where the
// glyphs are, its width measured); the plot's cursor at plot_column and the
// colour bar's strip running through the map; the contact sheet's layout and
// its area-averaging shrink; a frame with an overlay through the renderer.

#include <gtest/gtest.h>

#include <cmath>

#include "render/canvas.hpp"
#include "render/color_bar_pass.hpp"
#include "render/color_map.hpp"
#include "render/contact_sheet.hpp"
#include "render/overlay_layout.hpp"
#include "render/plot_pass.hpp"
#include "render/text_rasterizer.hpp"

using namespace myofem::render;

namespace {

RgbImage blank(int width, int height, std::uint8_t value = 200) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(3 * static_cast<std::size_t>(width) * height, value);
  return image;
}

double luminance(const Eigen::Vector3f& c) { return 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z(); }

}  // namespace

TEST(ColorMap, PublishedEndsAndMonotoneLightness) {
  // viridis #440154 .. #fde725, magma #000004 .. #fcfdbf
  EXPECT_TRUE(map_color(ColorMapKind::viridis, 0.0).isApprox(Eigen::Vector3f(0.267004f, 0.004874f, 0.329415f), 1e-5f));
  EXPECT_TRUE(map_color(ColorMapKind::viridis, 1.0).isApprox(Eigen::Vector3f(0.993248f, 0.906157f, 0.143936f), 1e-5f));
  EXPECT_TRUE(map_color(ColorMapKind::magma, 1.0).isApprox(Eigen::Vector3f(0.987053f, 0.991438f, 0.749504f), 1e-5f));
  EXPECT_EQ(map_color(ColorMapKind::viridis, -3.0), map_color(ColorMapKind::viridis, 0.0));
  EXPECT_EQ(map_color(ColorMapKind::viridis, NAN), map_color(ColorMapKind::viridis, 0.0));
  for (ColorMapKind map : {ColorMapKind::viridis, ColorMapKind::magma})
    for (int k = 1; k <= 100; ++k)
      EXPECT_GT(luminance(map_color(map, k / 100.0)), luminance(map_color(map, (k - 1) / 100.0))) << color_map_name(map) << k;
  // diverging: light in the middle, darker toward both ends
  const double middle = luminance(map_color(ColorMapKind::coolwarm, 0.5));
  EXPECT_GT(middle, luminance(map_color(ColorMapKind::coolwarm, 0.0)) + 0.2);
  EXPECT_GT(middle, luminance(map_color(ColorMapKind::coolwarm, 1.0)) + 0.2);
}

TEST(OverlayLayout, InsideTheImageAndScaledByItsHeight) {
  for (auto [width, height] : {std::pair{1280, 720}, std::pair{320, 180}, std::pair{640, 800}, std::pair{2, 2}}) {
    const OverlayLayout layout = overlay_layout(width, height);
    for (const PixelBox& box : {layout.plot_panel, layout.color_bar})
      if (width >= 64) {
        EXPECT_GE(box.x, 0);
        EXPECT_LE(box.right(), width);
        EXPECT_GE(box.y, 0);
        EXPECT_LE(box.bottom(), height);
      }
    EXPECT_GE(layout.font_px, 8);
    const PixelBox& area = layout.plot_area;
    if (width >= 320) {
      EXPECT_GT(area.x, layout.plot_panel.x);
      EXPECT_LT(area.right(), layout.plot_panel.right());
    }
  }
  EXPECT_EQ(overlay_layout(1280, 720).font_px, 18);
  const PixelBox area{100, 10, 201, 50};
  EXPECT_EQ(plot_column(area, 0.0, 2.0, 0.0), 100);
  EXPECT_EQ(plot_column(area, 0.0, 2.0, 1.0), 200);
  EXPECT_EQ(plot_column(area, 0.0, 2.0, 2.0), 300);
  EXPECT_EQ(plot_column(area, 0.0, 2.0, 9.0), 300);
  EXPECT_EQ(tick_label(277000.0), "2.77e5");
  EXPECT_EQ(tick_label(-0.0015), "-1.5e-3");
  EXPECT_EQ(tick_label(2648.3), "2648");
  EXPECT_EQ(tick_label(0.0), "0");
}

TEST(TextRasterizer, InkWhereTheGlyphsAre) {
  TextRasterizer text;
  RgbImage image = blank(200, 40);
  Canvas canvas(image);
  const int width = text.width("t = 1.500 s", 18);
  EXPECT_GT(width, 60);
  EXPECT_LT(width, 140);
  EXPECT_GT(text.width("WWW", 18), text.width("iii", 18));
  EXPECT_EQ(text.width("ab", 18), text.width("a", 18) + text.width("b", 18));
  text.draw(canvas, 10, 25, "t = 1.500 s", 18, Eigen::Vector3f::Zero());
  int ink = 0, outside = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool dark = image.at(x, y)[0] < 100;
      const bool inside = x >= 10 && x < 10 + width && y >= 25 - text.ascent(18) && y <= 25 + text.descent(18);
      (inside ? ink : outside) += dark;
    }
  EXPECT_GT(ink, 60);
  EXPECT_EQ(outside, 0);
  EXPECT_THROW(TextRasterizer("/no/such/font.ttf"), std::exception);
  EXPECT_EQ(decode_utf8("l/l\xE2\x82\x80"), std::u32string(U"l/l\u2080"));
  EXPECT_EQ(decode_utf8("\xFF"), std::u32string(U"?"));
}

TEST(PlotPass, TheCursorStandsAtTheTimesColumn) {
  TextRasterizer text;
  for (const double cursor : {0.0, 0.8, 2.0}) {
    RgbImage image = blank(640, 360);
    Canvas canvas(image);
    const OverlayLayout layout = overlay_layout(640, 360);
    Plot plot;
    for (int k = 0; k <= 20; ++k) {
      plot.times.push_back(0.1 * k);
      plot.values.push_back(std::sin(0.1 * k));
    }
    plot.low = 0.0;
    plot.high = 1.0;
    plot.cursor_time = cursor;
    draw_plot(plot, layout, text, canvas);
    const int column = plot_column(layout.plot_area, 0.0, 2.0, cursor);
    const int mid_row = layout.plot_area.y + layout.plot_area.height / 4;
    const std::uint8_t* rgb = image.at(column, mid_row);
    EXPECT_GT(rgb[0], 180) << cursor;
    EXPECT_LT(rgb[1], 80) << cursor;
    const std::uint8_t* beside = image.at(column + 6 < layout.plot_area.right() ? column + 6 : column - 6, mid_row);
    EXPECT_GT(beside[1], 150) << "the cursor is a line, not a band";
  }
}

TEST(ColorBarPass, TheStripRunsThroughTheMap) {
  TextRasterizer text;
  RgbImage image = blank(640, 360);
  Canvas canvas(image);
  const OverlayLayout layout = overlay_layout(640, 360);
  ColorBar bar;
  bar.low = 0.0;
  bar.high = 2.5;
  bar.label = "displacement";
  bar.units = "cm";
  draw_color_bar(bar, layout, text, canvas);
  const PixelBox& strip = layout.color_bar;
  const int row = strip.y + strip.height / 2;
  for (const double t : {0.0, 0.5, 1.0}) {
    const int column = strip.x + static_cast<int>(std::lround(t * (strip.width - 1)));
    const Eigen::Vector3f expected = map_color(ColorMapKind::viridis, t);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(column, row)[c], 255.0 * expected[c], 1.0) << t;
  }
}

TEST(ContactSheet, LayoutAndAreaAveragingShrink) {
  const ContactSheetLayout layout = contact_sheet_layout(10, 1280, 720);
  EXPECT_EQ(layout.columns, 4);
  EXPECT_EQ(layout.rows, 3);
  EXPECT_EQ(layout.tile_width, 320);
  EXPECT_EQ(layout.tile_height, 180);
  EXPECT_EQ(layout.width, 2 * layout.margin + 4 * 320 + 3 * layout.gap);
  EXPECT_EQ(layout.tile(5).x, layout.tile(1).x);
  EXPECT_EQ(layout.tile(5).y, layout.tile(1).y + 180 + layout.label_height + layout.gap);
  EXPECT_EQ(layout.label(5).y, layout.tile(5).bottom());
  EXPECT_EQ(contact_sheet_layout(100, 1280, 720).columns, max_columns);
  EXPECT_EQ(contact_sheet_layout(1, 200, 100).tile_width, 200);  // never wider than the frame
  EXPECT_THROW(contact_sheet_layout(0, 10, 10), std::invalid_argument);

  // 3 x 2 pixels to 2 x 1: each output pixel the area-weighted mean of 1.5 x 2 inputs
  RgbImage image = blank(3, 2, 0);
  const std::uint8_t values[6] = {0, 90, 180, 30, 120, 210};
  for (int p = 0; p < 6; ++p) image.pixels[3 * p] = values[p];
  const RgbImage small = downscale(image, 2, 1);
  EXPECT_EQ(small.at(0, 0)[0], static_cast<int>(std::lround((0 + 30 + 0.5 * (90 + 120)) / 3.0)));
  EXPECT_EQ(small.at(1, 0)[0], static_cast<int>(std::lround((180 + 210 + 0.5 * (90 + 120)) / 3.0)));
}
