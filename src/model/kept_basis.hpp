#pragma once
/// @file kept_basis.hpp
/// A scene's reduced basis kept across runs ([reduction] basis_cache): what
/// the basis build (model/reduced_model.hpp) computes that the integration
/// needs, stored bit for bit, so that a rerun of the same model (another
/// duration, activation after t = 0, camera, frame range or output) skips
/// the build and integrates the same numbers: the basis Phi and M Phi, the
/// kept modes' omega^2, the linear force split's projection (Phi^T K_0 Phi,
/// Phi^T C_0 Phi, Phi^T f_0: projected as the basis grew, which a fresh
/// projection would round otherwise), the fast modes' added damping, the
/// coordinates' atol scales, the cubature's elements and weights, and the
/// build's summary for --stats.
///
/// Format, version 1. Little-endian; u32/u64 unsigned, i64 two's complement
/// in a u64, f64 IEEE-754 binary64; a matrix is u64 rows, u64 columns, then
/// its f64 entries column by column; a string u64 length, then its bytes.
///
///     offset  size  field
///      0       8    magic "MYOFEMRB" (ASCII, no terminator)
///      8       4    u32 format version = 1
///     12       4    u32 basis algorithm version (model/basis_key.hpp)
///     16       8    u64 checksum: FNV-1a-64 of every byte from offset 24 to the end
///     24       8    u64 file size in bytes
///     32       8    u64 key (model/basis_key.hpp)
///     40            matrix Phi (n x r), matrix M Phi (n x r), matrix omega^2 (modes x 1),
///                   i64 modes, corrections, derivatives, dropped (the basis' columns by origin),
///                   u32 linear part (0 or 1), then if 1: matrix Phi^T K_0 Phi (r x r),
///                   matrix Phi^T C_0 Phi (r x r), matrix Phi^T f_0 (r x 1),
///                   matrix added damping (r x r or 0 x 0), matrix atol scale (r x 1),
///                   u32 cubature (0 or 1), then if 1: u64 count k, k x (i64 element, f64 weight),
///                   i64 candidates, kept, exact, samples, unphysical, f64 fit error,
///                   then the build's summary (model::ReductionSummary, in its order: its
///                   counts as i64, its times and frequencies as f64, linearised_about as a string)
///
/// A file that is truncated, corrupted, of another format or algorithm
/// version, or kept for another key is refused (InputError naming why).

#include <cstdint>
#include <optional>
#include <string>

#include "model/reduced_model.hpp"
#include "solve/projected_system.hpp"
#include "solve/reduced_basis.hpp"
#include "solve/reduced_cubature.hpp"
#include "util/errors.hpp"

namespace myofem::model {

inline constexpr std::uint32_t kept_basis_version = 1;

struct KeptBasis {
  std::uint64_t key = 0;
  solve::ReducedBasis basis;
  std::optional<solve::ProjectedLinearPart> linear;  ///< the force's linear split on the basis (without a joint)
  Eigen::MatrixXd added_damping;                     ///< r x r, or empty
  Eigen::VectorXd atol_scale;                        ///< r
  std::optional<solve::CubatureFit> cubature;        ///< the fit's rule and figures
  ReductionSummary summary;                          ///< the build's (read_from, read_seconds, kept_in not kept)
};

/// Writes it atomically (whole or not at all).
/// @throws InputError(path, 0, why) when it cannot be written
void write_kept_basis(const std::string& path, const KeptBasis& kept);

/// A sound kept basis that this run cannot use: kept for another model (the
/// scene was edited) or by another basis algorithm (myofem was updated). The
/// ordinary way a kept basis goes out of date, so it is rebuilt without a
/// warning, as the cage is.
class StaleKeptBasis : public InputError {
 public:
  using InputError::InputError;
};

/// Reads and verifies a kept basis for `key`.
/// @throws StaleKeptBasis(path, 0, why) for one of another key or algorithm version
/// @throws InputError(path, 0, why) for a file that cannot be read, is not a
///         kept basis, is truncated or corrupted, or of another format version
KeptBasis read_kept_basis(const std::string& path, std::uint64_t key);

}  // namespace myofem::model
