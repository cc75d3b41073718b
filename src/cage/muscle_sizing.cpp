#include "cage/muscle_sizing.hpp"

#include <cmath>
#include <stdexcept>

namespace myofem::cage {

double max_isometric_force(double volume, double fiber_length) {
  if (!(volume > 0.0) || !(fiber_length > 0.0))
    throw std::invalid_argument("max_isometric_force: volume and fiber length must be > 0");
  return specific_tension * volume / fiber_length;
}

double scaled_youngs_modulus(double length) {
  if (!(length > 0.0)) throw std::invalid_argument("scaled_youngs_modulus: length must be > 0");
  return frog_youngs_modulus * length / frog_length;
}

void scaled_damping(double length, double& mass, double& stiffness) {
  if (!(length > 0.0)) throw std::invalid_argument("scaled_damping: length must be > 0");
  const double frequency_ratio = std::sqrt(frog_length / length);  // omega / omega_frog
  mass = frog_mass_damping * frequency_ratio;
  stiffness = clip_stiffness_damping / frequency_ratio;
}

}  // namespace myofem::cage
