#pragma once
/// @file overlay.hpp
/// What is drawn over a frame, in image space, after the 3D passes: lines of
/// text (the time, the activation), a live plot of one quantity against time
/// with a cursor at the frame's time, and a colour bar for the field on the
/// surfaces. Plain data, part of a Frame; where each piece goes is
/// overlay_layout.hpp's.

#include <optional>
#include <string>
#include <vector>

#include "render/color_map.hpp"

namespace myofem::render {

/// The key of a surface field's colours.
struct ColorBar {
  ColorMapKind map = ColorMapKind::viridis;
  double low = 0.0;    ///< the value at the map's t = 0, in `units`
  double high = 1.0;   ///< the value at t = 1
  std::string label;   ///< e.g. "fiber stretch"
  std::string units;   ///< e.g. "l/l0", "dyne/cm^2" (empty: none)
};

/// One quantity against time over the clip; the part up to the cursor is
/// drawn solid, the rest faint, and the cursor marks the frame's time.
struct Plot {
  std::vector<double> times;   ///< s, increasing (the clip's frame times)
  std::vector<double> values;  ///< one per time, in `units`
  double cursor_time = 0.0;    ///< s, the frame's time
  double low = 0.0;            ///< the value axis' ends (low < high)
  double high = 1.0;
  std::string label;           ///< e.g. "muscle force"
  std::string units;           ///< e.g. "dyne"
};

struct Overlay {
  std::vector<std::string> lines;  ///< text at the top left, one entry per line (UTF-8)
  std::optional<Plot> plot;
  std::optional<ColorBar> color_bar;
  bool empty() const { return lines.empty() && !plot && !color_bar; }
};

}  // namespace myofem::render
