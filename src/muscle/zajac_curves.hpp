#pragma once
/// @file zajac_curves.hpp
/// The dimensionless Zajac/Hill musculotendon curves of Chen & Zeltzer 1992
/// (DESIGN.md, "The paper's model"; numbers from shared/reference/zajac_curves.md).
///
/// Conventions for every function here:
/// - forces are normalised by the maximum isometric force F0 (dimensionless);
/// - fiber length is normalised by the optimal fiber length l0 (l_norm = l / l0,
///   1 = optimal);
/// - fiber velocity is normalised by l0 Vmax (v_norm = v / (l0 Vmax)); negative is
///   shortening, -1 is the maximum shortening velocity;
/// - tendon strain is (l_T - l_slack) / l_slack, positive in tension.
///
/// Each function returns the value and its exact derivative with respect to its
/// argument (the Jacobians need both). At a kink the slope is the one-sided
/// slope of the branch the point belongs to. All are pure, allocation-free and
/// thread-safe; NaN input gives NaN output.

namespace myofem::muscle {

/// A curve's value f(x) and slope df/dx at one point.
struct CurveValue {
  double value;
  double slope;
};

// --- force-velocity parameters (zajac_curves.md section 3b) ---

/// Eccentric plateau of f_V: f_V(v) -> F_ecc as v -> +infinity.
inline constexpr double force_velocity_eccentric_plateau = 1.8;
/// Shortening rate k of f_V(v) = 1 + atan(k v) / atan(k) on -1 < v <= 0.
inline constexpr double force_velocity_shortening_rate = 5.0;

/// Lengthening rate k_e of f_V(v) = 1 + (F_ecc - 1) (2/pi) atan(k_e v) on v > 0,
/// chosen so that f_V is C1 at v = 0:
/// \f$ k_e = \frac{k / \operatorname{atan}(k)}{(F_{ecc} - 1)\, 2/\pi} \f$ (about 7.148).
double force_velocity_lengthening_rate();

// --- tendon force-strain parameters (zajac_curves.md section 4b) ---

/// Strain at the end of the tendon's toe region.
inline constexpr double tendon_toe_strain = 0.0123;
/// Linear coefficient of the toe polynomial f_T = c1 eps + c3 eps^3.
inline constexpr double tendon_toe_linear = 8.920;
/// Cubic coefficient of the toe polynomial f_T = c1 eps + c3 eps^3.
inline constexpr double tendon_toe_cubic = 63025.0;
/// Strain s_k at which the rounded knee of f_T ends: on 0 < eps < s_k the
/// linear toe term c1 eps becomes a quintic ramp, C2 at both ends (its slope
/// rises from 0 to c1, peaking at 1.512 c1 at 0.6 s_k). Without it f_T's slope
/// jumps from 0 to c1 = 8.92 as a tendon goes slack, and so does the tendon's
/// stiffness-proportional damping force: a jump in the equations of motion
/// that made CVODE's step fall to 1e-14 s at tight tolerances. f_T is
/// unchanged for eps <= 0 (a slack tendon pulls nothing) and eps >= s_k; in
/// between it is lower by at most 0.1975 c1 s_k = 8.8e-4 (at eps = s_k / 3).
/// SIMM's own curve, a cubic spline through (-0.001, 0), (0, 0),
/// (0.00131, 0.0108), is rounded there too.
inline constexpr double tendon_knee_strain = 5e-4;

/// Active force-length curve f_L of Delp 1990 (SIMM): a natural cubic spline
/// through its 15 control points. Zero outside [0.401, 1.621]; clamped at >= 0
/// (slope 0 where clamped). f_L(1) = 1.0002, peak 1.0004 near l = 1.007.
/// @param[in] l_norm fiber length / optimal fiber length l0
/// @return f_L (fraction of F0) and df_L/dl_norm
CurveValue active_force_length(double l_norm);

/// Passive force-length curve of the paper:
/// \f$ f_{PE}(l) = 4 (l - 1)^2 \f$ for l >= 1, else 0. C1, unbounded above.
/// @param[in] l_norm fiber length / optimal fiber length l0
/// @return f_PE (fraction of F0) and df_PE/dl_norm
CurveValue passive_force_length(double l_norm);

/// Alternative passive force-length curve: Delp's SIMM default, a natural cubic
/// spline through the 13 points of passive_force_length.csv (0 up to l = 1,
/// 0.035 at 1.1, ..., 2.0 from l = 1.6 on). Softer than 4 (l - 1)^2 up to
/// l = 1.5 and saturating at 2.0 beyond l = 1.6 (the spline stays within
/// 2e-7 of 0 on [0.8, 1] and overshoots 2.0 by at most 0.001 on [1.6, 2]).
/// Zero below l = 0.8, held at 2.0 (slope 0) beyond l = 2; clamped at >= 0
/// (slope 0 where clamped).
/// @param[in] l_norm fiber length / optimal fiber length l0
/// @return f_PE (fraction of F0) and df_PE/dl_norm
CurveValue passive_force_length_delp(double l_norm);

/// Force-velocity curve f_V, piecewise arctan, C1 at v = 0 and strictly
/// increasing on (-1, inf):
/// - 0 for v <= -1,
/// - \f$ 1 + \operatorname{atan}(k v)/\operatorname{atan}(k) \f$ for -1 < v <= 0,
/// - \f$ 1 + (F_{ecc} - 1)(2/\pi)\operatorname{atan}(k_e v) \f$ for v > 0,
/// so f_V(-1) = 0, f_V(0) = 1 and f_V -> F_ecc = 1.8 as v -> inf.
/// @param[in] v_norm fiber velocity / (l0 Vmax); negative = shortening
/// @return f_V (dimensionless multiplier) and df_V/dv_norm
CurveValue force_velocity(double v_norm);

/// Tendon force-strain curve f_T (a fit to Delp's SIMM tendon curve):
/// - 0 for eps <= 0 (a tendon does not push),
/// - \f$ 8.920\,\varepsilon + 63025\,\varepsilon^3 \f$ for 0 < eps <= 0.0123 (toe),
///   with the linear term rounded on 0 < eps < 5e-4 (tendon_knee_strain: C2 at 0),
/// - linear beyond, continuing the toe's value (0.227) and slope (37.525) at
///   0.0123, so f_T is C1 there; f_T(0.033) = 1.004.
/// @param[in] strain tendon strain (l_T - l_slack) / l_slack
/// @return f_T (fraction of F0) and df_T/dstrain
CurveValue tendon_force_strain(double strain);

}  // namespace myofem::muscle
