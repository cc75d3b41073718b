#pragma once
/// @file muscle_sizing.hpp
/// The paper's linear muscle (Chen and Zeltzer 1992, section 5: a 6 cm frog
/// gastrocnemius, E = 1000 dyne/cm^2, nu = 0.49, rho = 1.04 g/cm^3,
/// F0 = 2.77 N) scaled to a muscle of another size, for the scene that
/// `myofem cage` writes:
/// - F0 from the physiological cross-section (PCSA = volume / fiber length)
///   at the paper's specific tension. The paper gives the frog's F0 and
///   length; its cross-section is that of the paper's mesh as this project
///   models it (scenes/frog_sag.toml: 1 x 1 cm, 6 cm long), so
///   sigma = 2.77e5 dyne / 1 cm^2 = 2.77e5 dyne/cm^2 (27.7 N/cm^2, within
///   the 20-35 N/cm^2 measured for vertebrate muscle);
/// - E grows with the length, E = 1000 L / 6 cm, so that gravity strains
///   the muscle as it strains the frog (the strain of a hanging body is
///   rho g L / E);
/// - Rayleigh damping follows the natural frequencies, which then go as
///   sqrt(E / rho) / L, i.e. as (L / 6 cm)^(-1/2): the frog clip's mass
///   factor 2 / s times that, and ten times its stiffness factor, 3e-3 s,
///   divided by it, so each mode keeps its damping ratio. The tenfold
///   stiffness damping: a cage has many more bricks than the frog's four,
///   and their lightly damped high modes (README, "Why the two simulation
///   targets are out of reach") set CVODE's steps; at 3e-4 s the shipped
///   own_muscle clip took 32,200 steps (9.3 s of CPU), at 3e-3 s 6,800
///   (2.9 s), and the sag still rings (the lowest mode's damping ratio stays
///   below 0.1).

namespace myofem::cage {

inline constexpr double frog_length = 6.0;                  ///< cm
inline constexpr double frog_max_isometric_force = 2.77e5;  ///< dyne
inline constexpr double frog_cross_section = 1.0;           ///< cm^2 (1 x 1 cm)
inline constexpr double specific_tension = frog_max_isometric_force / frog_cross_section;  ///< dyne/cm^2
inline constexpr double frog_youngs_modulus = 1000.0;       ///< dyne/cm^2
inline constexpr double frog_poisson_ratio = 0.49;
inline constexpr double frog_density = 1.04;                ///< g/cm^3
inline constexpr double frog_mass_damping = 2.0;            ///< 1/s (scenes/frog_sag.toml)
inline constexpr double frog_stiffness_damping = 3e-4;      ///< s
inline constexpr double clip_stiffness_damping = 10.0 * frog_stiffness_damping;  ///< s, for a frog-sized cage

/// F0 = sigma PCSA, PCSA = volume / fiber_length; dyne.
/// @param[in] volume the muscle's, cm^3, > 0
/// @param[in] fiber_length cm, > 0
double max_isometric_force(double volume, double fiber_length);

/// E = 1000 dyne/cm^2 x length / 6 cm.
double scaled_youngs_modulus(double length);

/// The Rayleigh factors for a muscle of this length, as the frog's scaled.
/// @param[in] length cm, > 0
/// @param[out] mass 1/s
/// @param[out] stiffness s
void scaled_damping(double length, double& mass, double& stiffness);

}  // namespace myofem::cage
