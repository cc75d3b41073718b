#include "muscle/tendon_segment.hpp"

#include "muscle/tendon.hpp"
#include "muscle/zajac_curves.hpp"

namespace myofem::muscle {

TendonSegment tendon_segment(const Eigen::Vector3d& node, const Eigen::Vector3d& attachment, double rest_length,
                             double max_force) {
  TendonSegment s;
  const Eigen::Vector3d r = attachment - node;
  s.length = r.norm();
  if (s.length < 1e-12) return s;
  s.direction = r / s.length;
  const CurveValue f = tendon_force_strain((s.length - rest_length) / rest_length);
  s.tension = max_force * f.value;
  s.stiffness = max_force * f.slope / rest_length;
  const Eigen::Matrix3d outer = s.direction * s.direction.transpose();
  s.hessian = s.stiffness * outer + (s.tension / s.length) * (Eigen::Matrix3d::Identity() - outer);
  return s;
}

TendonSegment viscous_tendon_segment(const TendonSegment& elastic, double rate, double damping_ratio, double node_mass,
                                     double& damping) {
  TendonSegment s = elastic;
  damping = 0.0;
  if (!(s.length >= 1e-12)) return s;
  const ViscoelasticTension t = viscoelastic_tension(s.tension, s.stiffness, 0.0, rate, damping_ratio, node_mass);
  s.tension = t.tension;
  s.stiffness = t.stiffness;
  damping = t.damping;
  const Eigen::Matrix3d outer = s.direction * s.direction.transpose();
  s.hessian = s.stiffness * outer + (s.tension / s.length) * (Eigen::Matrix3d::Identity() - outer);
  return s;
}

}  // namespace myofem::muscle
