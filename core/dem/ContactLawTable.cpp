#include "dem/ContactLawTable.hpp"

#include <cmath>
#include <map>
#include <utility>

#include "dem/RestitutionDamping.hpp"

namespace bedshear {

double restitution_damping(double e, bool clipped) {
  return -2 * std::sqrt(5.0 / 6.0) * calibrated_beta(e, clipped);
}

namespace {

// One calibration per restitution value: it is a root search over impact integrations.
class DampingOf {
 public:
  explicit DampingOf(bool clipped) : clipped_(clipped) {}
  double operator()(double e) {
    const auto it = cache_.find(e);
    if (it != cache_.end()) return it->second;
    return cache_[e] = restitution_damping(e, clipped_);
  }

 private:
  bool clipped_;
  std::map<double, double> cache_;
};

}  // namespace

ContactLawTable::ContactLawTable(std::vector<PairLaw> laws) : laws_(std::move(laws)) {
  coef_.reserve(laws_.size());
  for (const PairLaw& l : laws_) coef_.push_back(bedshear::coefficients(l));
}

ContactLawTable ContactLawTable::grain_pairs(const std::vector<Material>& materials, bool clipped) {
  const std::size_t n = materials.size();
  DampingOf damping(clipped);
  std::vector<PairLaw> laws(n * n);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const Material &ma = materials[a], &mb = materials[b];
      PairLaw& l = laws[a * n + b];
      l.E_star = effective_youngs(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus,
                                  mb.poisson_ratio);
      l.G_star =
          effective_shear(ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus, mb.poisson_ratio);
      l.damp = damping(0.5 * (ma.restitution + mb.restitution));
      l.mu = 0.5 * (ma.friction + mb.friction);
      l.mu_roll = 0.5 * (ma.rolling_friction + mb.rolling_friction);
      l.clip = clipped;
    }
  return ContactLawTable(std::move(laws));
}

ContactLawTable ContactLawTable::walls(const std::vector<Material>& materials, bool clipped,
                                       bool rigid, int wall_material) {
  DampingOf damping(clipped);
  std::vector<PairLaw> laws(materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const Material& m = materials[k];
    const Material& w = wall_material >= 0 ? materials[wall_material] : m;
    PairLaw& l = laws[k];
    if (rigid) {
      l.E_star = m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);
      l.G_star = m.youngs_modulus / (2 * (2 - m.poisson_ratio) * (1 + m.poisson_ratio));
    } else {
      l.E_star =
          effective_youngs(m.youngs_modulus, m.poisson_ratio, w.youngs_modulus, w.poisson_ratio);
      l.G_star =
          effective_shear(m.youngs_modulus, m.poisson_ratio, w.youngs_modulus, w.poisson_ratio);
    }
    l.damp = damping(m.restitution);
    l.mu = m.friction;
    l.mu_roll = m.rolling_friction;
    l.clip = clipped;
  }
  return ContactLawTable(std::move(laws));
}

bool ContactLawTable::any_rolling() const {
  for (const PairLaw& l : laws_)
    if (l.mu_roll > 0) return true;
  return false;
}

}  // namespace bedshear
