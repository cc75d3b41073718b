#pragma once
/// @file muscle_elements.hpp
/// A MuscleSystem's force remainder (LinearForceSplit) as elements, for an
/// element cubature of the reduced model (solve/reduced_cubature.hpp):
///   - each fiber segment, a two-node element (its tension and its
///     stiffness-proportional damping);
///   - with a large-deformation material, each brick's elastic force (60 DOFs);
///   - each tendon, a one-node element kept exact (they are few, each on its
///     own node, and what holds the muscle: a fit would trade one for another).
/// Contact with colliders is not per element (any boundary node may touch):
/// a system with it is refused.

#include <stdexcept>
#include <vector>

#include "model/muscle_system.hpp"
#include "solve/element_remainder.hpp"

namespace myofem::model {

class MuscleElements : public solve::ElementRemainder {
 public:
  /// @param[in] system kept by reference (must outlive this)
  /// @throws std::invalid_argument when the system has contact
  explicit MuscleElements(const MuscleSystem& system);

  int num_elements() const override { return static_cast<int>(m_elements.size()); }
  const std::vector<int>& element_dofs(int e) const override { return m_elements[static_cast<std::size_t>(e)].dofs; }
  bool exact(int e) const override { return m_elements[static_cast<std::size_t>(e)].kind == Kind::tendon; }
  void element_force(int e, double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                     Eigen::VectorXd& force) const override;
  void element_tangents(int e, double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                        Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const override;

  int num_fibers() const { return m_num_fibers; }
  int num_bricks() const { return m_num_bricks; }
  int num_tendons() const { return m_num_tendons; }

 private:
  enum class Kind { fiber, brick, tendon };
  struct Element {
    Kind kind;
    int index;  ///< fiber, brick, or tendon within its group
    int group;  ///< tendon group
    std::vector<int> nodes;
    std::vector<int> dofs;  ///< 3 per node, free numbering, -1 fixed
  };
  Eigen::Vector3d position(const Element& element, int a, const Eigen::VectorXd& displacement) const;

  const MuscleSystem& m_system;
  std::vector<Element> m_elements;
  int m_num_fibers = 0, m_num_bricks = 0, m_num_tendons = 0;
};

}  // namespace myofem::model
