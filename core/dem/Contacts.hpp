#pragma once
// Grain-grain contacts: Hertz-Mindlin with tangential history and Coulomb friction (HertzMindlin),
// optional rolling resistance, damping from the restitution (RestitutionDamping), attractive
// end-of-contact force kept or clipped. Neighbour search: cell list + Verlet skin (NeighbourList),
// built only when the scene has two grains or more. The tangential history lives in arrays aligned
// with the neighbour list and is carried across rebuilds and periodic wraps (matched by pair).
// After each rebuild the contacts ask for the grains in spatial order (SpatialOrder); the list and
// its history follow the permutation (NeighbourList::permute).
// Pair constants mix the two materials: E*, G* by Hertz's rules; e, mu, mu_r as the mean.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "common/Params.hpp"
#include "dem/ContactBatch.hpp"
#include "dem/ContactLawTable.hpp"
#include "dem/ContactRecords.hpp"
#include "dem/HertzMindlin.hpp"
#include "dem/NeighbourList.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

class Contacts final : public Effect {
 public:
  static SectionSchema schema();
  Contacts(const Params& p, System& sys);
  std::string_view name() const override { return "contacts"; }

  void setup(System& sys) override;
  void add_grain_forces(System& sys) override;
  StepLimit step_limit(const System& sys) const override;
  void validate(const System& sys) const override;  // no grain starts above max_impact_speed
  Permutation wanted_order(const System& sys) override;
  void reorder(System& sys, const Permutation& p) override;
  void probe(const System& sys, std::map<std::string, double>& out) const override;
  void publish(const System& sys, std::vector<Dataset>& out) const override;
  GrainForce grain_force() const override {
    return {"force_contact_grains", "contact", "Hertz-Mindlin force from the other grains"};
  }
  void save(StateWriter& w) const override;
  void load(const StateReader& r) override;

  bool has_neighbour_search() const { return list_ != nullptr; }
  const NeighbourList* neighbour_list() const { return list_.get(); }
  std::size_t contact_count() const;
  const PairLaw& law(int material_a, int material_b) const {
    return laws_.law(material_a * n_materials_ + material_b);
  }

 private:
  void rebuild(const System& sys);
  void evaluate_batch(System& sys, double dt, double h);  // and adds its forces
  // Fills row_of_ for the list as it is (after a build, a reorder or a load).
  void describe_rows();

  bool clip_;
  double skin_;
  double max_impact_speed_;

  int n_materials_ = 0;
  ContactLawTable laws_;
  bool rolling_ = false;       // some pair has rolling resistance
  std::vector<int> material_;  // per grain

  std::unique_ptr<NeighbourList> list_;
  ContactSlots slots_;  // per neighbour-list slot
  std::vector<std::int64_t> ids_at_build_;
  std::unique_ptr<ContactBatch> batch_;
  std::vector<std::int32_t> row_of_;  // per list slot: its row (grain i)
  std::vector<double> reach_;         // per grain: h/2 |v*|, how far its damping window reaches
  bool started_ = false;              // see save_contact_history()
  const Vec3 *ve_ = nullptr, *we_ = nullptr;  // velocities of this evaluation's damping
  bool loaded_ = false;
  bool order_due_ = false;  // the list was rebuilt: the grains may be put in spatial order
  // History read from a checkpoint for a list that could not be restored as is, by grain ids.
  std::map<std::pair<std::int64_t, std::int64_t>, Vec3> pending_;
};

}  // namespace bedshear
