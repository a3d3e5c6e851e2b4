#include "verification/fluid/FlowSeries.hpp"

#include <cmath>
#include <numbers>

namespace bedshear::verify {

namespace {
constexpr double pi = std::numbers::pi;
}

double couette_startup(double z, double t, double U, double h, double nu) {
  double s = 0;
  for (int n = 1; n < 2000000; ++n) {
    const double decay = std::exp(-n * n * pi * pi * nu * t / (h * h));
    const double term = ((n % 2) ? -1.0 : 1.0) / n * std::sin(n * pi * z / h) * decay;
    s += term;
    if (decay < 1e-18) break;
  }
  return U * (z / h + 2 / pi * s);
}

double duct_velocity(double y, double z, double U, double W, double H) {
  double s = 0;
  for (int n = 1; n < 4000000; n += 2) {
    const double k = n * pi / W;
    const double ratio = std::exp(k * (z - H)) * -std::expm1(-2 * k * z) / -std::expm1(-2 * k * H);
    s += 4 / (n * pi) * std::sin(k * y) * ratio;
    if (ratio * 4 / (n * pi) < 1e-17) break;
  }
  return U * s;
}

double duct_flow_rate(double U, double W, double H) {
  double s = 0;
  const int N = 2000001;
  for (int n = 1; n <= N; n += 2) s += std::tanh(n * pi * H / (2 * W)) / (double(n) * n * n);
  s += 1 / (4.0 * (N + 1.0) * (N + 1.0));  // tail of sum over odd n > N of 1/n^3 (tanh = 1)
  return 8 * U * W * W / (pi * pi * pi) * s;
}

double duct_bottom_force(double U, double W, double H, double mu, double L) {
  double s = 0;
  for (int n = 1; n < 100000; n += 2) {
    const double term = 1 / (n * std::sinh(n * pi * H / W));
    s += term;
    if (term < 1e-18) break;
  }
  return 8 * mu * U / pi * s * L;
}

}  // namespace bedshear::verify
