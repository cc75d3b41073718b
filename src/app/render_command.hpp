#pragma once
/// @file render_command.hpp
/// `myofem render SCENE -o DIR [--from-cache F] [--frames A:B] [--size WxH] [--movie F.mp4]`.

#include <ostream>
#include <string>

namespace myofem::app {

struct RenderRequest {
  std::string scene_path;
  std::string output_dir;
  std::string frames;  ///< "A:B" (B exclusive), empty for all
  std::string size;    ///< "WxH", empty for the scene's
  std::string movie;   ///< .mp4 path, empty for none
  std::string from_cache;  ///< trajectory cache to draw from instead of simulating, empty for none
  bool print_stats = false;
};

/// Simulates as far as the last requested frame (on the same steps as a full
/// run, so any range reproduces the full clip's frames byte for byte), or
/// takes the states from a trajectory cache that matches the scene (no
/// simulation; the same bytes, as the cache holds the very samples), draws
/// frames A..B-1 and writes them as DIR/frame_NNNN.png (atomically, encoded
/// on another thread); then the movie through ffmpeg when asked and installed.
void run_render(const RenderRequest& request, std::ostream& log);

}  // namespace myofem::app
