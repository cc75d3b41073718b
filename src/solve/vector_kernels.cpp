#include "solve/vector_kernels.hpp"

#include <nvector/nvector_serial.h>

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>

namespace myofem::solve {

namespace {

using Vector = Eigen::Map<Eigen::VectorXd>;

Vector view(N_Vector v) { return Vector(NV_DATA_S(v), NV_LENGTH_S(v)); }

// z = a x + b y (z may be x or y: entry by entry)
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  view(z) = a * view(x) + b * view(y);
}

void constant(realtype c, N_Vector z) { view(z).setConstant(c); }

void product(N_Vector x, N_Vector y, N_Vector z) { view(z) = view(x).cwiseProduct(view(y)); }

void quotient(N_Vector x, N_Vector y, N_Vector z) { view(z) = view(x).cwiseQuotient(view(y)); }

void scale(realtype c, N_Vector x, N_Vector z) { view(z) = c * view(x); }

void absolute(N_Vector x, N_Vector z) { view(z) = view(x).cwiseAbs(); }

void inverse(N_Vector x, N_Vector z) { view(z) = view(x).cwiseInverse(); }

void add_constant(N_Vector x, realtype b, N_Vector z) { view(z) = view(x).array() + b; }

realtype dot_product(N_Vector x, N_Vector y) { return view(x).dot(view(y)); }

realtype max_norm(N_Vector x) { return NV_LENGTH_S(x) > 0 ? view(x).cwiseAbs().maxCoeff() : 0.0; }

realtype weighted_square_sum(N_Vector x, N_Vector w) { return view(x).cwiseProduct(view(w)).squaredNorm(); }

realtype weighted_rms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}

// the serial vector's: the entries where id > 0 only, over the whole length
realtype weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  return (view(id).array() > 0.0).select(view(x).cwiseProduct(view(w)).array().square(), 0.0).sum();
}

realtype weighted_rms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / static_cast<double>(NV_LENGTH_S(x)));
}

// the serial vector's: the largest representable value for an empty vector
realtype minimum(N_Vector x) { return NV_LENGTH_S(x) > 0 ? view(x).minCoeff() : BIG_REAL; }

realtype weighted_l2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

realtype l1_norm(N_Vector x) { return view(x).lpNorm<1>(); }

// one pass: z = sum_i c_i X_i (z may be any X_i: each entry is read before written)
int linear_combination(int count, realtype* c, N_Vector* x, N_Vector z) {
  if (count < 1) return -1;
  const sunindextype n = NV_LENGTH_S(z);
  realtype* out = NV_DATA_S(z);
  if (count == 1) {
    scale(c[0], x[0], z);
    return 0;
  }
  if (count == 2) {
    linear_sum(c[0], x[0], c[1], x[1], z);
    return 0;
  }
  for (sunindextype j = 0; j < n; ++j) {
    realtype sum = c[0] * NV_Ith_S(x[0], j);
    for (int i = 1; i < count; ++i) sum += c[i] * NV_Ith_S(x[i], j);
    out[j] = sum;
  }
  return 0;
}

// Z_i = a_i x + Y_i
int scale_add_multi(int count, realtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) view(z[i]) = a[i] * view(x) + view(y[i]);
  return 0;
}

}  // namespace

void install_vector_kernels(N_Vector serial) {
  if (!serial || N_VGetVectorID(serial) != SUNDIALS_NVEC_SERIAL)
    throw std::invalid_argument("install_vector_kernels: not a serial N_Vector");
  N_Vector_Ops ops = serial->ops;
  ops->nvlinearsum = &linear_sum;
  ops->nvconst = &constant;
  ops->nvprod = &product;
  ops->nvdiv = &quotient;
  ops->nvscale = &scale;
  ops->nvabs = &absolute;
  ops->nvinv = &inverse;
  ops->nvaddconst = &add_constant;
  ops->nvdotprod = &dot_product;
  ops->nvmaxnorm = &max_norm;
  ops->nvwrmsnorm = &weighted_rms_norm;
  ops->nvwrmsnormmask = &weighted_rms_norm_masked;
  ops->nvmin = &minimum;
  ops->nvwl2norm = &weighted_l2_norm;
  ops->nvl1norm = &l1_norm;
  ops->nvlinearcombination = &linear_combination;
  ops->nvscaleaddmulti = &scale_add_multi;
  // the local reductions, alike (one process: the same as the global ones)
  ops->nvdotprodlocal = &dot_product;
  ops->nvmaxnormlocal = &max_norm;
  ops->nvminlocal = &minimum;
  ops->nvl1normlocal = &l1_norm;
  ops->nvwsqrsumlocal = &weighted_square_sum;
  ops->nvwsqrsummasklocal = &weighted_square_sum_masked;
  // N_VCompare, N_VInvTest, N_VConstrMask, N_VMinQuotient (constraints,
  // never on CVODE's BDF path here) and the vector-array operations (their
  // generic forms call the operations above) stay the library's
}

}  // namespace myofem::solve
