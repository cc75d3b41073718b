#include "fem/hex20.hpp"

namespace myofem::fem::hex20 {

// C3D20: corners 1-8, then mid-edge nodes of the bottom face (9-12), the top
// face (13-16) and the four vertical edges (17-20); comments give 1-based ids.
const std::array<std::array<int, dim>, num_nodes> natural_coords = {{
    {-1, -1, -1},  // 1 corner
    {+1, -1, -1},  // 2 corner
    {+1, +1, -1},  // 3 corner
    {-1, +1, -1},  // 4 corner
    {-1, -1, +1},  // 5 corner
    {+1, -1, +1},  // 6 corner
    {+1, +1, +1},  // 7 corner
    {-1, +1, +1},  // 8 corner
    {0, -1, -1},   // 9  mid 1-2
    {+1, 0, -1},   // 10 mid 2-3
    {0, +1, -1},   // 11 mid 3-4
    {-1, 0, -1},   // 12 mid 4-1
    {0, -1, +1},   // 13 mid 5-6
    {+1, 0, +1},   // 14 mid 6-7
    {0, +1, +1},   // 15 mid 7-8
    {-1, 0, +1},   // 16 mid 8-5
    {-1, -1, 0},   // 17 mid 1-5
    {+1, -1, 0},   // 18 mid 2-6
    {+1, +1, 0},   // 19 mid 3-7
    {-1, +1, 0},   // 20 mid 4-8
}};

const std::array<Edge, num_edges> edges = {{
    {0, 8, 1},   // along xi, zeta = -1
    {1, 9, 2},   // along eta
    {3, 10, 2},  // along xi
    {0, 11, 3},  // along eta
    {4, 12, 5},  // along xi, zeta = +1
    {5, 13, 6},  // along eta
    {7, 14, 6},  // along xi
    {4, 15, 7},  // along eta
    {0, 16, 4},  // along zeta
    {1, 17, 5},  // along zeta
    {2, 18, 6},  // along zeta
    {3, 19, 7},  // along zeta
}};

const std::array<std::array<int, 4>, dim> edges_along = {{
    {0, 2, 4, 6},
    {1, 3, 5, 7},
    {8, 9, 10, 11},
}};

const std::array<std::array<int, num_face_nodes>, num_faces> faces = {{
    {0, 3, 2, 1, 11, 10, 9, 8},     // S1 zeta = -1
    {4, 5, 6, 7, 12, 13, 14, 15},   // S2 zeta = +1
    {0, 1, 5, 4, 8, 17, 12, 16},    // S3 eta = -1
    {1, 2, 6, 5, 9, 18, 13, 17},    // S4 xi = +1
    {2, 3, 7, 6, 10, 19, 14, 18},   // S5 eta = +1
    {3, 0, 4, 7, 11, 16, 15, 19},   // S6 xi = -1
}};

void shape_functions(const Eigen::Vector3d& xi, ShapeValues& values) {
  for (int i = 0; i < num_nodes; ++i) {
    const auto& c = natural_coords[i];
    const double a = 1.0 + c[0] * xi[0];
    const double b = 1.0 + c[1] * xi[1];
    const double g = 1.0 + c[2] * xi[2];
    if (c[0] != 0 && c[1] != 0 && c[2] != 0) {
      // corner: 1/8 (1+xi xi_i)(1+eta eta_i)(1+zeta zeta_i)(xi xi_i + eta eta_i + zeta zeta_i - 2)
      values[i] = 0.125 * a * b * g * (c[0] * xi[0] + c[1] * xi[1] + c[2] * xi[2] - 2.0);
    } else if (c[0] == 0) {
      values[i] = 0.25 * (1.0 - xi[0] * xi[0]) * b * g;
    } else if (c[1] == 0) {
      values[i] = 0.25 * a * (1.0 - xi[1] * xi[1]) * g;
    } else {
      values[i] = 0.25 * a * b * (1.0 - xi[2] * xi[2]);
    }
  }
}

void shape_gradients(const Eigen::Vector3d& xi, ShapeGradients& gradients) {
  for (int i = 0; i < num_nodes; ++i) {
    const auto& c = natural_coords[i];
    const double a = 1.0 + c[0] * xi[0];
    const double b = 1.0 + c[1] * xi[1];
    const double g = 1.0 + c[2] * xi[2];
    if (c[0] != 0 && c[1] != 0 && c[2] != 0) {
      const double s = c[0] * xi[0] + c[1] * xi[1] + c[2] * xi[2] - 2.0;
      gradients(i, 0) = 0.125 * c[0] * b * g * (s + a);
      gradients(i, 1) = 0.125 * c[1] * a * g * (s + b);
      gradients(i, 2) = 0.125 * c[2] * a * b * (s + g);
    } else if (c[0] == 0) {
      const double q = 1.0 - xi[0] * xi[0];
      gradients(i, 0) = -0.5 * xi[0] * b * g;
      gradients(i, 1) = 0.25 * q * c[1] * g;
      gradients(i, 2) = 0.25 * q * b * c[2];
    } else if (c[1] == 0) {
      const double q = 1.0 - xi[1] * xi[1];
      gradients(i, 0) = 0.25 * c[0] * q * g;
      gradients(i, 1) = -0.5 * xi[1] * a * g;
      gradients(i, 2) = 0.25 * a * q * c[2];
    } else {
      const double q = 1.0 - xi[2] * xi[2];
      gradients(i, 0) = 0.25 * c[0] * b * q;
      gradients(i, 1) = 0.25 * a * c[1] * q;
      gradients(i, 2) = -0.5 * xi[2] * a * b;
    }
  }
}

}  // namespace myofem::fem::hex20
