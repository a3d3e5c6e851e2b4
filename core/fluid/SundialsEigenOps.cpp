#include "fluid/SundialsEigenOps.hpp"

#include <Eigen/Dense>

namespace bedshear {

namespace {

using Vec = Eigen::Map<Eigen::VectorXd>;

Vec map(N_Vector v) {
  return {N_VGetArrayPointer_Serial(v), static_cast<Eigen::Index>(N_VGetLength_Serial(v))};
}

void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  map(z) = a * map(x) + b * map(y);
}
void constant(sunrealtype c, N_Vector z) {
  map(z).setConstant(c);
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  map(z) = map(x).cwiseProduct(map(y));
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  map(z) = map(x).cwiseQuotient(map(y));
}
void scale(sunrealtype c, N_Vector x, N_Vector z) {
  map(z) = c * map(x);
}
sunrealtype dot(N_Vector x, N_Vector y) {
  return map(x).dot(map(y));
}
sunrealtype wsqrsum(N_Vector x, N_Vector w) {
  return map(x).cwiseProduct(map(w)).squaredNorm();
}
sunrealtype wrmsnorm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum(x, w) / static_cast<double>(N_VGetLength_Serial(x)));
}
int linear_combination(int n, sunrealtype* c, N_Vector* X, N_Vector z) {
  Vec out = map(z);
  // z may be X[0] (SUNDIALS allows it): start from it in place.
  if (X[0] == z)
    out *= c[0];
  else
    out = c[0] * map(X[0]);
  for (int i = 1; i < n; ++i) out += c[i] * map(X[i]);
  return 0;
}

}  // namespace

void use_eigen_ops(N_Vector v) {
  v->ops->nvlinearsum = linear_sum;
  v->ops->nvconst = constant;
  v->ops->nvprod = prod;
  v->ops->nvdiv = div;
  v->ops->nvscale = scale;
  v->ops->nvdotprod = dot;
  v->ops->nvwrmsnorm = wrmsnorm;
  v->ops->nvwsqrsumlocal = wsqrsum;
  v->ops->nvlinearcombination = linear_combination;
}

}  // namespace bedshear
