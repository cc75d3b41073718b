#pragma once
/// @file cage_command.hpp
/// `myofem cage SURFACE -o DIR`: a C3D20 cage around a user's muscle surface
/// (src/cage), written as DIR/cage.inp with a ready scene DIR/scene.toml; one
/// JSON object on stdout. Nothing is written to DIR unless the cage is made.

#include <ostream>
#include <string>
#include <vector>

namespace myofem::app {

struct CageRequest {
  std::string surface;
  std::string output_dir;
  std::string unit = "cm";          ///< mm, cm or m
  std::string bricks;               ///< "AxBxC", empty: from the shape
  std::string fiber_direction;      ///< "x,y,z", empty: along the cage
  std::vector<std::string> attach;  ///< "BONE[:DIST]"
};

/// @param[out] out the JSON report, one line
/// @param[out] log warnings, one line each
void run_cage(const CageRequest& request, std::ostream& out, std::ostream& log);

}  // namespace myofem::app
