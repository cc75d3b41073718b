#pragma once
/// @file color_map.hpp
/// Perceptual colour maps for fields on surfaces: viridis and magma
/// (sequential, lightness rising monotonically) and coolwarm (diverging,
/// for signed fields about a centre value). Display RGB in [0, 1].

#include <Eigen/Core>

namespace myofem::render {

enum class ColorMapKind { viridis, magma, coolwarm };

/// The map's colour at t (clamped to [0, 1]; NaN gives the t = 0 end),
/// linear between 65 samples of the published tables.
Eigen::Vector3f map_color(ColorMapKind map, double t);

/// The map's name ("viridis").
const char* color_map_name(ColorMapKind map);

namespace detail {
inline constexpr int num_color_map_samples = 65;
extern const float viridis_samples[num_color_map_samples][3];
extern const float magma_samples[num_color_map_samples][3];
extern const float coolwarm_samples[num_color_map_samples][3];
}  // namespace detail

}  // namespace myofem::render
