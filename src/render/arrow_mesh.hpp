#pragma once
/// @file arrow_mesh.hpp
/// Force arrows as triangle geometry: each arrow is a closed cylinder shaft
/// and a cone head, so arrows are shaded (and cast shadows) like any surface.

#include <Eigen/Core>

#include <vector>

#include "render/frame.hpp"

namespace myofem::render {

/// Proportions of an arrow with shaft radius r and length L: the head is
/// min(6 r, L / 2) long and a third of that in radius (2 r when the arrow is
/// long enough); the shaft is min(r, head radius / 2) in radius. An arrow
/// shorter than 1e-6 cm is left out.
struct ArrowShape {
  float shaft_radius;
  float head_radius;
  float head_length;
};

/// The proportions of one arrow (see ArrowShape).
/// @param[in] radius nominal shaft radius, cm (> 0)
/// @param[in] length arrow length, cm
ArrowShape arrow_shape(float radius, float length);

/// Facets around the axis for the arrows of one frame: enough that the
/// nearest arrow's head, as it shows in the image, has edges of about 5
/// pixels, between 8 and 24 (llvmpipe pays per triangle, and most arrows are
/// a few pixels wide).
/// @param[in] arrows tails and vectors, cm
/// @param[in] radius nominal shaft radius, cm
/// @param[in] camera the frame's camera
/// @param[in] image_height pixels
int arrow_num_sides(const std::vector<Arrow>& arrows, float radius, const Camera& camera, int image_height);

/// All arrows as one mesh of `color`, with outward per-vertex normals. Each
/// arrow has 6 num_sides + 2 vertices and 5 num_sides triangles.
/// Throws std::invalid_argument unless radius > 0 and num_sides >= 3.
/// @param[in] arrows tails and vectors, cm
/// @param[in] radius nominal shaft radius, cm
/// @param[in] color display RGB of the mesh
/// @param[in] num_sides facets around the axis
SurfaceMesh build_arrow_mesh(const std::vector<Arrow>& arrows, float radius, const Eigen::Vector3f& color,
                             int num_sides = 12);

}  // namespace myofem::render
