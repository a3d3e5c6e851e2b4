#pragma once
// The Hertz-Mindlin constants of a scene's contacts, built once from its materials and owned by
// the effect that uses them: grain-grain pairs (Contacts) or each grain material against the
// walls (Walls). Both effects' forces and time-step bounds read them from here, so that the
// damping from the restitution and the mixing rules are written once.
#include <cstddef>
#include <vector>

#include "dem/HertzMindlin.hpp"
#include "grains/Material.hpp"

namespace bedshear {

// damp = -2 sqrt(5/6) beta of a contact of restitution e, beta calibrated for a clipped normal
// force (RestitutionDamping).
double restitution_damping(double e, bool clipped);

class ContactLawTable {
 public:
  ContactLawTable() = default;
  // Pair (a, b) at a * n + b: E*, G* by Hertz's rules; e, mu, mu_r as the mean.
  static ContactLawTable grain_pairs(const std::vector<Material>& materials, bool clipped);
  // Per grain material k: R* = R, m* = m against a half-space of `wall_material` (< 0: the
  // grain's own), or a rigid wall (E* = E/(1-nu^2), G* = E/(2(2-nu)(1+nu))); the restitution
  // and friction are the grain's.
  static ContactLawTable walls(const std::vector<Material>& materials, bool clipped, bool rigid,
                               int wall_material);

  std::size_t size() const { return laws_.size(); }
  bool empty() const { return laws_.empty(); }
  const PairLaw& law(std::size_t k) const { return laws_[k]; }
  // The batch's form of law(k); the address is stable for the table's life.
  const LawCoefficients& coefficients(std::size_t k) const { return coef_[k]; }
  bool any_rolling() const;  // some law has rolling resistance

 private:
  explicit ContactLawTable(std::vector<PairLaw> laws);
  std::vector<PairLaw> laws_;
  std::vector<LawCoefficients> coef_;  // aligned with laws_
};

}  // namespace bedshear
