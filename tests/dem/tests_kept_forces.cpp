// The contacts' forces are written only by the steps whose state can be read
// (Simulation::step(keep_contact_forces)): the physics and every published force stay those of
// steps that keep them all, publishing after a step that kept none is refused, and a checkpoint
// says which it was.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "common/Error.hpp"
#include "dem/Contacts.hpp"
#include "dem/Walls.hpp"
#include "tests/SameBits.hpp"
#include "tests/dem/FallingBed.hpp"
#include "tests/io/MemoryState.hpp"

namespace bedshear {
namespace {

using test::falling_bed;
using test::MemoryState;
using test::Without;

Simulation bed() {
  DemOptions o;
  o.gravity = true;
  return make_dem_simulation(falling_bed(), o);
}

std::map<std::string, std::vector<double>> published(const Simulation& sim) {
  std::vector<Dataset> out;
  for (const auto& e : sim.effects()) e->publish(sim.system(), out);
  std::map<std::string, std::vector<double>> by;
  for (const auto& d : out) by[d.name] = d.data;
  return by;
}

using test::same_bits;

TEST(KeptContactForces, StepsThatKeepNoForceChangeNoBitOfTheStateOrOfTheList) {
  // 30 000 steps of 2 us: the grains land, pile up and slide, contacts form and break.
  Simulation every = bed(), last = bed();
  for (int k = 0; k < 30000; ++k) {
    every.step();
    last.step(k + 1 == 30000);
  }
  const GrainSet &a = every.system().grains, &b = last.system().grains;
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  EXPECT_TRUE(same_bits(a.force, b.force));
  const auto pa = published(every), pb = published(last);
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& [name, data] : pa) EXPECT_TRUE(same_bits(data, pb.at(name))) << name;
  // Both kinds of contact must be in the list for the comparison to mean something.
  const auto* c = dynamic_cast<const Contacts*>(every.find("contacts"));
  const auto* w = dynamic_cast<const Walls*>(every.find("walls"));
  EXPECT_GT(c->contact_count(), 30u);
  EXPECT_GT(w->contact_count(), 5u);
}

TEST(KeptContactForces, PublishingAfterAStepThatKeptNoneIsRefusedNamingTheRemedy) {
  Simulation sim = bed();
  for (int k = 0; k < 30000; ++k) sim.step(false);
  for (const char* name : {"contacts", "walls"}) {
    SCOPED_TRACE(name);
    std::vector<Dataset> out;
    try {
      sim.find(name)->publish(sim.system(), out);
      ADD_FAILURE() << "published forces that were not kept";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find("keep_contact_forces"), std::string::npos) << what;
    }
  }
  sim.step();  // one step that keeps them: the list is published again
  EXPECT_NO_THROW(published(sim));
}

TEST(KeptContactForces, CheckpointSaysWhetherTheLastStepKeptThem) {
  Simulation sim = bed();
  for (int k = 0; k < 30000; ++k) sim.step(false);
  MemoryState unkept;
  for (const auto& e : sim.effects()) e->save(unkept);
  EXPECT_EQ(unkept.get_int("contacts/forces_kept").at(0), 0);
  EXPECT_EQ(unkept.get_int("walls/forces_kept").at(0), 0);
  sim.step();
  MemoryState kept;
  for (const auto& e : sim.effects()) e->save(kept);
  EXPECT_EQ(kept.get_int("contacts/forces_kept").at(0), 1);

  auto restored = [&](const StateReader& r) {
    DemOptions o;
    o.gravity = true;
    System copy =
        single_material_system(test::glass(0.3), sim.system().domain, sim.system().clock.dt);
    copy.grains = sim.system().grains;
    copy.clock = sim.system().clock;
    auto s = std::make_unique<Simulation>(make_dem_simulation(std::move(copy), o));
    for (auto& e : s->effects()) e->load(r);
    s->resume();
    return s;
  };
  EXPECT_THROW(published(*restored(unkept)), Error);
  EXPECT_TRUE(same_bits(published(*restored(kept)).at("contacts/force_normal"),
                        published(sim).at("contacts/force_normal")));
  // Every checkpoint written before the flag existed kept them.
  const Without no_contacts_flag(kept, "contacts/forces_kept");
  const Without old(no_contacts_flag, "walls/forces_kept");
  EXPECT_NO_THROW(published(*restored(old)));
}

}  // namespace
}  // namespace bedshear
