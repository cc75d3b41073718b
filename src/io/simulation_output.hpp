#pragma once
/// @file simulation_output.hpp
/// `myofem simulate`'s CSVs, one row per output:
/// - the probe's: time_s, force_dyn, activation [, elbow_angle_deg with a
///   [joint]] [, ux, uy, uz: the node set's mean displacement, cm, with
///   --nset] [, penetration_cm with colliders];
/// - every node's displacement (--displacements): time_s, then ux_<id>,
///   uy_<id>, uz_<id> per mesh node in mesh order (input ids), cm.

#include <Eigen/Core>

#include "fem/mesh.hpp"
#include "io/csv_table.hpp"
#include "model/simulation_probe.hpp"

namespace myofem::io {

/// An empty table with the columns of what `probe` reads.
CsvTable probe_table(const model::SimulationProbe& probe);
/// Appends a reading (of the probe the table was made for) as a row.
void add_reading(CsvTable& table, const model::ProbeReading& reading);

/// An empty table of every node's displacement.
CsvTable nodal_displacement_table(const fem::Mesh& mesh);
/// Appends the displacement at `time` (full 3n, cm) as a row.
void add_nodal_displacement(CsvTable& table, double time, const Eigen::VectorXd& displacement);

}  // namespace myofem::io
