// A tendon between two moving ends: the tension follows the force-strain
// curve, is zero when slack, and the Hessian is the derivative of the pull on
// the node (central differences), symmetric, with the pulls on the two ends
// equal and opposite.

#include <gtest/gtest.h>

#include "muscle/tendon_segment.hpp"
#include "muscle/zajac_curves.hpp"

using namespace myofem;

TEST(TendonSegment, PullsAlongTheTendonWithTheCurvesTensionAndItsHessianIsTheDerivative) {
  const Eigen::Vector3d node(0.1, -0.3, 0.2), attachment(0.9, 2.4, -0.6);
  const double length = (attachment - node).norm(), rest = 0.97 * length, max_force = 3e6;
  const muscle::TendonSegment s = muscle::tendon_segment(node, attachment, rest, max_force);
  EXPECT_NEAR(s.length, length, 1e-15);
  EXPECT_NEAR(s.tension, max_force * muscle::tendon_force_strain((length - rest) / rest).value, 1e-6);
  EXPECT_GT(s.tension, 0.0);
  EXPECT_TRUE(s.direction.isApprox((attachment - node) / length, 1e-15));
  // the node's pull T e, differentiated in the node: -H (and +H in the attachment)
  const double h = 1e-7;
  Eigen::Matrix3d by_node, by_attachment;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
    auto pull = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& p) {
      const auto t = muscle::tendon_segment(x, p, rest, max_force);
      return Eigen::Vector3d(t.tension * t.direction);
    };
    by_node.col(k) = (pull(node + step, attachment) - pull(node - step, attachment)) / (2 * h);
    by_attachment.col(k) = (pull(node, attachment + step) - pull(node, attachment - step)) / (2 * h);
  }
  const double scale = s.hessian.cwiseAbs().maxCoeff();
  EXPECT_LT((by_node + s.hessian).cwiseAbs().maxCoeff(), 1e-6 * scale);
  EXPECT_LT((by_attachment - s.hessian).cwiseAbs().maxCoeff(), 1e-6 * scale);
  EXPECT_LT((s.hessian - s.hessian.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(TendonSegment, IsSlackBelowItsRestLengthAndWithoutDirectionWhenItsEndsMeet) {
  const Eigen::Vector3d node(0.0, 0.0, 0.0), attachment(0.0, 1.0, 0.0);
  const auto slack = muscle::tendon_segment(node, attachment, 1.2, 1e6);
  EXPECT_EQ(slack.tension, 0.0);
  EXPECT_TRUE(slack.hessian.isZero());
  const auto met = muscle::tendon_segment(node, node, 1.0, 1e6);
  EXPECT_EQ(met.tension, 0.0);
  EXPECT_TRUE(met.direction.isZero());
}
