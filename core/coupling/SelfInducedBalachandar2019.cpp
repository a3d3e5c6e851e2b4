#include "coupling/SelfInducedBalachandar2019.hpp"

#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "common/Flatten.hpp"
#include "common/Suggest.hpp"

namespace bedshear {

namespace {

// Trapezoidal rule in y = ln(lambda) over [-24, 4] with step 0.6: the sum matches
// (1 + x)^(-3/2) to 1.1e-4 relative for 0 <= x <= 1e8 and its integral (2) to 6e-6
// (test SelfInducedBalachandar2019.KernelSum).
constexpr double kYMin = -24, kYMax = 4, kH = 0.6;

}  // namespace

SelfInducedBalachandar2019::SelfInducedBalachandar2019() {
  const double gamma_3_2 = 0.5 * std::sqrt(std::numbers::pi);
  const int n = static_cast<int>(std::lround((kYMax - kYMin) / kH)) + 1;
  for (int j = 0; j < n; ++j) {
    const double y = kYMin + j * kH;
    a_.push_back(kH * std::exp(1.5 * y - std::exp(y)) / gamma_3_2);
    b_.push_back(std::exp(y));
  }
}

void SelfInducedBalachandar2019::resize(std::size_t grains) {
  if (modes_.size() != grains * a_.size()) modes_.assign(grains * a_.size(), {});
}

void SelfInducedBalachandar2019::advance(std::size_t i, const Vec3& f, double dt, double s2,
                                         double nu) {
  if (dt <= 0) return;
  const double ts = s2 / (2 * nu);
  Vec3* m = &modes_[i * a_.size()];
  for (std::size_t j = 0; j < a_.size(); ++j) {
    // Exact over an interval of constant force: m <- e m + f (t_s / b) (1 - e).
    const double x = b_[j] * dt / ts;
    const double decay = std::exp(-x);
    m[j] = decay * m[j] + (dt * (x > 1e-8 ? -std::expm1(-x) / x : 1 - 0.5 * x)) * f;
  }
}

Vec3 SelfInducedBalachandar2019::velocity(std::size_t i, double s2, double rho,
                                          double alpha) const {
  const Vec3* m = &modes_[i * a_.size()];
  Vec3 s;
  for (std::size_t j = 0; j < a_.size(); ++j) s += a_[j] * m[j];
  const double g0 = std::pow(2 * std::numbers::pi * s2, -1.5);
  return (2.0 / 3.0 * g0 / (rho * alpha)) * s;
}

void SelfInducedBalachandar2019::save(StateWriter& w, const std::string& prefix) const {
  w.put(prefix + "modes", flatten(modes_));
}

void SelfInducedBalachandar2019::load(const StateReader& r, const std::string& prefix) {
  if (!r.has(prefix + "modes")) return;
  modes_ = unflatten(r.get_real(prefix + "modes"));
  if (modes_.size() % a_.size() != 0)
    throw InputError("drag.self_induced", "the saved self-induced velocity history is damaged",
                     "restart from a checkpoint written by a run of this scene");
}

void SelfInducedBalachandar2019::reorder(const Permutation& p) {
  permute(modes_, p, a_.size());
}

double spread_variance(const GrainWeights& w, std::size_t i, const Vec3& x, const Grid& grid) {
  const double lx = grid.hi.x - grid.lo.x, ly = grid.hi.y - grid.lo.y;
  const auto nearest = [](double d, double period, bool periodic) {
    return periodic ? d - period * std::round(d / period) : d;
  };
  const auto cells_xy = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny);
  double var = 0;
  for (std::size_t e = w.start[i]; e < w.start[i + 1]; ++e) {
    const std::size_t c = w.cell[e];
    const int ci = static_cast<int>(c % static_cast<std::size_t>(grid.nx));
    const int cj = static_cast<int>((c / static_cast<std::size_t>(grid.nx)) %
                                    static_cast<std::size_t>(grid.ny));
    const int ck = static_cast<int>(c / cells_xy);
    const Vec3 xc = grid.centre(ci, cj, ck);
    const double dx = nearest(xc.x - x.x, lx, grid.periodic_x);
    const double dy = nearest(xc.y - x.y, ly, grid.periodic_y);
    const double dz = xc.z - x.z;
    const double hz = grid.dz(ck);
    // Per axis: the offset of the cell centre and the cell's own top-hat.
    var += w.weight[e] * ((dx * dx + dy * dy + dz * dz) / 3 +
                          (grid.dx() * grid.dx() + grid.dy() * grid.dy() + hz * hz) / 36);
  }
  return 2 * var;
}

const std::vector<std::string>& self_induced_names() {
  static const std::vector<std::string> names{"none", "balachandar2019"};
  return names;
}

std::unique_ptr<SelfInducedBalachandar2019> make_self_induced(const std::string& name,
                                                              const std::string& where) {
  if (name == "none") return nullptr;
  if (name == "balachandar2019") return std::make_unique<SelfInducedBalachandar2019>();
  throw InputError(where,
                   "unknown self-induced velocity correction '" + name + "'" +
                       did_you_mean(name, self_induced_names()),
                   "choose none or balachandar2019");
}

}  // namespace bedshear
