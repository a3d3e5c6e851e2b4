// Defaults live in the schemas alone: an effect built in C++ with no keys set carries each
// schema default into the state it builds, and make_effect refuses what the scene reader
// refuses (an unknown key, a value of another kind, out of bounds, not a choice).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/Error.hpp"
#include "common/ParamCheck.hpp"
#include "common/Params.hpp"
#include "dem/Contacts.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/Walls.hpp"
#include "effects/Registry.hpp"
#include "fluid/FluidEffect.hpp"
#include "scene/SceneSchema.hpp"
#include "sim/MakeEffect.hpp"
#include "tests/Messages.hpp"

using namespace bedshear;
using test::has;

namespace {

System liquid_box() {
  System sys;
  sys.domain.lo = {0, 0, 0};
  sys.domain.hi = {0.01, 0.01, 0.02};
  sys.domain.periodic[0] = true;
  return sys;
}

}  // namespace

TEST(MakeEffect, SchemaDefaultsReachTheBuiltLiquid) {
  const Params d = Params::defaults(FluidEffect::schema());
  System sys = liquid_box();
  make_effect<FluidEffect>(sys);
  ASSERT_TRUE(sys.fluid);
  EXPECT_EQ(sys.fluid->density, d.real("density"));
  EXPECT_EQ(sys.fluid->viscosity, d.real("viscosity"));
  // And a key set in C++ wins over the default.
  System other = liquid_box();
  make_effect<FluidEffect>(other, {{"viscosity", 2.5}});
  EXPECT_EQ(other.fluid->viscosity, 2.5);
}

TEST(MakeEffect, UnsetDemOptionsAreTheSchemaDefaults) {
  // tensile: contacts and walls "kept" (no clipping); walls "half_space" of the grain's own
  // material: E* = E / (2 (1 - nu^2)).
  EXPECT_EQ(Params::defaults(Contacts::schema()).text("tensile"), "kept");
  EXPECT_EQ(Params::defaults(Walls::schema()).text("convention"), "half_space");
  Material m;
  Domain box;
  box.periodic[0] = false;
  Simulation sim = make_dem_simulation(single_material_system(m, box, 1e-6));
  const auto* c = dynamic_cast<const Contacts*>(sim.find("contacts"));
  const auto* w = dynamic_cast<const Walls*>(sim.find("walls"));
  ASSERT_TRUE(c && w);
  EXPECT_FALSE(c->law(0, 0).clip);
  EXPECT_FALSE(w->law(0).clip);
  const double nu = m.poisson_ratio;
  EXPECT_NEAR(w->law(0).E_star, m.youngs_modulus / (2 * (1 - nu * nu)), 1e-6);
}

TEST(MakeEffect, RefusesWhatTheSceneReaderRefuses) {
  System sys = liquid_box();
  const std::string unknown = test::message_of([&] {
    make_effect<Contacts>(sys, {{"skni", 1e-4}});
  });
  EXPECT_TRUE(has(unknown, "contacts.skni: unknown key, did you mean 'skin'?")) << unknown;
  const std::string bounds = test::message_of([&] {
    make_effect<Contacts>(sys, {{"skin", -1e-4}});
  });
  EXPECT_TRUE(has(bounds, "contacts.skin: value -0.0001 is out of bounds > 0")) << bounds;
  const std::string kind = test::message_of([&] {
    make_effect<Contacts>(sys, {{"skin", std::string("wide")}});
  });
  EXPECT_TRUE(has(kind, "contacts.skin: expected")) << kind;
  const std::string choice = test::message_of([&] {
    make_effect<Walls>(sys, {{"convention", std::string("rigd")}});
  });
  EXPECT_TRUE(has(choice, "walls.convention: 'rigd' is not a choice, did you mean 'rigid'?"))
      << choice;
}

TEST(MakeEffect, EveryDefaultPassesItsOwnSchema) {
  // A default the reader would refuse if written out (out of bounds, not finite, not a choice)
  // is a key a user cannot set to its own default.
  std::vector<SectionSchema> schemas = scene_sections();
  const EffectRegistry reg = builtin_effects();
  for (const auto& e : reg.entries()) schemas.push_back(e.schema);
  std::size_t checked = 0;
  for (const SectionSchema& s : schemas)
    for (const ParamSpec& p : s.params)
      if (p.default_value) {
        EXPECT_NO_THROW(check_param(s, p.key, *p.default_value)) << s.name << "." << p.key;
        ++checked;
      }
  EXPECT_GT(checked, 50u);
}
