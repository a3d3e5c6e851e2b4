#include "analysis/BlockAverage.hpp"

#include <cmath>
#include <limits>

namespace bedshear::analysis {

namespace {

double standard_error(const std::vector<double>& x, double mean) {
  double s = 0;
  for (double v : x) s += (v - mean) * (v - mean);
  const auto m = static_cast<double>(x.size());
  return std::sqrt(s / (m * (m - 1)));
}

std::vector<double> finite(const std::vector<double>& series) {
  std::vector<double> x;
  x.reserve(series.size());
  for (double v : series)
    if (std::isfinite(v)) x.push_back(v);
  return x;
}

}  // namespace

MeanError block_average(const std::vector<double>& series, int min_blocks) {
  std::vector<double> x = finite(series);
  MeanError r;
  r.samples = static_cast<int>(x.size());
  if (x.empty()) {
    r.mean = r.error = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double sum = 0;
  for (double v : x) sum += v;
  r.mean = sum / static_cast<double>(x.size());
  if (x.size() < 2) {
    r.error = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.error = standard_error(x, r.mean);
  for (int block = 2; static_cast<int>(x.size() / 2) >= std::max(2, min_blocks); block *= 2) {
    std::vector<double> y(x.size() / 2);
    for (std::size_t b = 0; b < y.size(); ++b) y[b] = 0.5 * (x[2 * b] + x[2 * b + 1]);
    x = std::move(y);
    double s = 0;
    for (double v : x) s += v;
    const double e = standard_error(x, s / static_cast<double>(x.size()));
    if (e > r.error) {
      r.error = e;
      r.block_size = block;
    }
  }
  return r;
}

MeanError independent_mean(const std::vector<double>& estimates) {
  std::vector<double> x = finite(estimates);
  MeanError r;
  r.samples = static_cast<int>(x.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return {nan, nan, 0, 1};
  double s = 0;
  for (double v : x) s += v;
  r.mean = s / static_cast<double>(x.size());
  r.error = x.size() < 2 ? nan : standard_error(x, r.mean);
  return r;
}

}  // namespace bedshear::analysis
