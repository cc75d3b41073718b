#pragma once
/// @file static_output.hpp
/// `myofem static`'s outputs: the CSV node,x,y,z,ux,uy,uz (ids of the input
/// mesh, rest positions and displacements in cm), and its report on the log:
/// the largest displacement, the [joint]'s angle and how deep each collider
/// was entered.

#include <ostream>

#include "fem/mesh.hpp"
#include "io/csv_table.hpp"
#include "model/model.hpp"
#include "model/static_solution.hpp"

namespace myofem::io {

/// One row per mesh node, in mesh order.
/// @param[in] displacement full 3n, cm
CsvTable static_displacement_table(const fem::Mesh& mesh, const Eigen::VectorXd& displacement);

/// The report's lines ("static: ...", "contact '...': ...").
void write_static_report(const model::Model& model, const model::StaticSolution& solution, std::ostream& log);

}  // namespace myofem::io
