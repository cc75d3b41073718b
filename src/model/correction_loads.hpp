#pragma once
/// @file correction_loads.hpp
/// The loads whose static responses K^-1 f join a reduced basis as static
/// corrections: what the model's motion answers to and a few low modes
/// cannot follow. Gravity and each [[nodal_load]] set; the fibers' force at
/// full activation; each tendon group's pull (a unit force on each of its
/// nodes toward its anchor: the response to the anchor moving, or the tendon
/// catching the muscle); each collider's push (a unit force along the
/// outward normal on each node at or near its surface).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "model/model.hpp"

namespace myofem::model {

struct CorrectionLoads {
  Eigen::MatrixXd loads;           ///< free DOFs of the muscle x k, dyne (any scale)
  std::vector<std::string> names;  ///< what each column is, for --stats
};

/// The loads at the free displacement u (the linearisation point), at t = 0.
CorrectionLoads correction_loads(const Model& model, const Eigen::VectorXd& displacement);

}  // namespace myofem::model
