#pragma once
/// @file reduction_settings.hpp
/// [reduction]: the scene opts into reduced dynamics, the Galerkin
/// projection of its equations onto the lowest modes of the model linearised
/// about its equilibrium at t = 0, plus static corrections (see
/// model/reduced_model.hpp). Plain data, read by read_reduction
/// (scene/table_readers.hpp).

#include <optional>
#include <string>

#include "util/settings_fields.hpp"

namespace myofem::scene {

struct ReductionSettings {
  int modes = 0;                      ///< the lowest modes kept; 0: those below cutoff_hz
  std::optional<double> cutoff_hz;    ///< Hz; default twice the [render] fps
  bool corrections = true;            ///< static corrections (gravity, loads, fibers, tendons, contact)
  /// Modal derivatives of the lowest this many kept modes (all pairs: m (m + 1) / 2
  /// vectors). The frog sag's best approximation in a basis of 30 modes and its
  /// corrections is 1.0e-2 of its length with none, 2.0e-3 with 6, 6.3e-5 with 8.
  int modal_derivatives = 8;
  bool damp_fast_modes = false;       ///< the reduced model's modes above the cutoff damped critically
  /// Element cubature of the fibers, tendons and large-deformation
  /// elasticity (model/muscle_cubature.hpp): the relative error of its fit
  /// to the reduced forces at the sample states; none: the whole mesh.
  std::optional<double> cubature_tolerance;
  /// A training run (model/training_basis.hpp): the full model from rest over
  /// this long, s; the POD of its states joins the basis. None: no run.
  std::optional<double> training_duration;
  std::optional<double> training_rtol;       ///< its CVODE rtol; none: 1e-3
  std::optional<int> training_snapshots;     ///< its states, evenly spaced; none: 50
  std::optional<double> training_tolerance;  ///< POD truncation, relative; none: 1e-4
  /// Where the basis is kept across runs (model/kept_basis.hpp), resolved;
  /// default `<scene>.basis` beside the scene; empty (basis_cache = false): nowhere.
  std::string basis_cache;
  std::string file;                   ///< the scene file, for messages
  int line = 0;                       ///< of the table, for messages

  /// The cutoff in Hz with its default for a clip at `fps`.
  double cutoff(double fps) const { return cutoff_hz.value_or(2.0 * fps); }
};
/// All in the fingerprint (the scene's only when [reduction] is present).
/// cutoff_hz as given: its default follows from [render] fps, which is in it.
template <class S, class Visitor, if_settings<S, ReductionSettings> = 0>
void visit_fields(S& s, Visitor&& visit) {
  using R = FieldRole;
  visit("modes", s.modes, R::trajectory);
  visit("cutoff_hz", s.cutoff_hz, R::trajectory);
  visit("corrections", s.corrections, R::trajectory);
  visit("modal_derivatives", s.modal_derivatives, R::trajectory);
  visit("damp_fast_modes", s.damp_fast_modes, R::trajectory);
  visit("cubature_tolerance", s.cubature_tolerance, R::trajectory);
  visit("training_duration", s.training_duration, R::added_later);
  visit("training_rtol", s.training_rtol, R::added_later);
  visit("training_snapshots", s.training_snapshots, R::added_later);
  visit("training_tolerance", s.training_tolerance, R::added_later);
  visit("basis_cache", s.basis_cache, R::presentation);  // where it is kept, not what it is
  visit("file", s.file, R::presentation);
  visit("line", s.line, R::presentation);
}

}  // namespace myofem::scene
