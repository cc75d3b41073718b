#pragma once
/// @file render_command.hpp
/// `myofem render SCENE -o DIR [--from-cache F] [--frames A:B] [--size WxH] [--movie F.mp4]
///  [--color-by FIELD] [--contact-sheet F.png [--every N]]`.

#include <ostream>
#include <string>

namespace myofem::app {

struct RenderRequest {
  std::string scene_path;
  std::string output_dir;  ///< empty: no frames written (a contact sheet only)
  std::string frames;  ///< "A:B" (B exclusive), empty for all
  std::string size;    ///< "WxH", empty for the scene's
  std::string movie;   ///< .mp4 path, empty for none
  std::string from_cache;  ///< trajectory cache to draw from instead of simulating, empty for none
  std::string color_by;    ///< overrides [render] color_by, empty for the scene's
  std::string contact_sheet;  ///< .png of every `every`-th frame of the range, empty for none
  long every = 1;             ///< the contact sheet's frame step
  bool print_stats = false;
};

/// Simulates as far as the last requested frame (on the same steps as a full
/// run, so any range reproduces the full clip's frames byte for byte), or the
/// whole clip first when a frame's look depends on it (movie_look.hpp), or
/// takes the states from a trajectory cache that matches the scene (no
/// simulation; the same bytes, as the cache holds the very samples), draws
/// frames A..B-1 and writes them as DIR/frame_NNNN.png (atomically, encoded
/// on another thread); then the contact sheet and the movie (through ffmpeg
/// when installed) when asked.
void run_render(const RenderRequest& request, std::ostream& log);

}  // namespace myofem::app
