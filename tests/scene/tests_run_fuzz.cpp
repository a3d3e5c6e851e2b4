// Every number of a small coupled scene, of a dry one and of one with explicit grains and every
// probe, replaced in turn by a hostile value
// (NaN, infinities, zero, negatives, the ends of double and of the integer types), then read,
// built and run for two fluid steps: each ends in a result, an InputError naming a key, or a
// NumericalError naming what failed; never another exception, a crash or a hang. Deterministic:
// the same sweep every time (one value at a time, then 1 800 seeded pairs), a few seconds.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"

using namespace bedshear;

namespace {

const std::string kCoupled = R"([domain]
size = [0.012, 0.012, 0.018]
periodic_x = true
periodic_y = true
lid = true
lid_velocity = [[0.0, 0.0], [0.0001, 0.05]]

[[materials]]
name = "glass"
density = 2500.0
youngs_modulus = 0.46e9
poisson_ratio = 0.245
restitution = 0.051
friction = 0.6

[[grains]]
species = "large"
material = "glass"
solid_volume = 2.0e-7
diameter = 3e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, 0.0]
region_hi = [0.012, 0.012, 0.008]
seed = 1

[[grains]]
species = "small"
material = "glass"
solid_volume = 2.0e-7
diameter = 2e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, 0.008]
region_hi = [0.012, 0.012, 0.016]
seed = 2

[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
density = 931.0
viscosity = 0.651
cells = [4, 4, 6]
[effects.void_fraction]
kernel = "gaussian"
[effects.drag]
[effects.pressure_gradient]
[effects.viscous_force]
[effects.virtual_mass]

[run]
dt = 1e-6
coupling_interval = 50
end_time = 0.0003
)";

// The dry one: walls in y, no lid, a taller box.
const std::string kDry = R"([domain]
size = [0.012, 0.012, 0.03]
periodic_x = true
lid = false

[[materials]]
name = "glass"
density = 2500.0
youngs_modulus = 0.46e9
poisson_ratio = 0.245
restitution = 0.051
friction = 0.6

[[grains]]
species = "s"
material = "glass"
count = 40
diameter = 2e-3
diameter_std = 1e-4
diameter_cut = 2e-4
region_lo = [0.0, 0.0, 0.0]
region_hi = [0.012, 0.012, 0.03]
seed = 3

[effects.gravity]
[effects.contacts]
[effects.walls]

[run]
dt = 1e-6
coupling_interval = 50
end_time = 0.0003
)";

// Explicit grains (positions, velocities, spins, some held), a second material with rolling
// friction, walls in y, every probe, the divided kernel and the Euler liquid.
const std::string kExplicit = R"([domain]
size = [0.012, 0.009, 0.012]
periodic_x = true
lid = true
lid_velocity = [[0.0, 0.02]]

[[materials]]
name = "glass"
density = 2500.0
[[materials]]
name = "steel"
density = 7800.0
youngs_modulus = 2.0e11
rolling_friction = 0.05

[[grains]]
species = "bed"
material = "glass"
positions = [[0.0015, 0.0015, 0.0015], [0.0045, 0.0015, 0.0015], [0.0075, 0.0045, 0.0015]]
diameters = [3e-3]
fixed_each = [1, 0, 1]
[[grains]]
species = "movers"
material = "steel"
positions = [[0.003, 0.0045, 0.006], [0.009, 0.006, 0.008]]
diameters = [2e-3, 2.5e-3]
velocities = [[0.01, 0.0, -0.02], [0.0, 0.005, 0.0]]
omegas = [[0.0, 5.0, 0.0], [1.0, 0.0, 0.0]]

[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
cells = [4, 3, 4]
method = "euler"
[effects.void_fraction]
kernel = "divided"
[effects.drag]
law = "kochhill"
[effects.pressure_gradient]
[effects.viscous_force]
[effects.virtual_mass]
[probes.wall_force]
[probes.flow_rate]
x = [0.002, 0.011]
[probes.fluid_velocity]
points = [[0.006, 0.0045, 0.01]]
[probes.momentum]
[probes.energy]

[run]
dt = 1e-6
coupling_interval = 20
end_time = 0.0001
)";

const std::vector<std::string> kHostile = {"nan",
                                           "inf",
                                           "-inf",
                                           "0",
                                           "-1",
                                           "1e-300",
                                           "1e300",
                                           "1e-12",
                                           "1e9",
                                           "2147483647",
                                           "9223372036854775807"};

struct Outcome {
  long long ran = 0, refused = 0, failed = 0;
};

// Reads, builds and runs `text` for at most two fluid steps; fails the test on anything but a
// result or one of the project's errors with a message.
void run_one(const std::string& text, const EffectRegistry& reg, Outcome& out) {
  try {
    Scene scene = parse_scene(text, "mutant.toml", reg);
    std::vector<std::string> warnings;
    auto sim = build_simulation(scene, reg, warnings);
    sim->run(scene.run.end_time, 2, {});
    ++out.ran;
  } catch (const InputError& e) {
    ++out.refused;
    EXPECT_NE(std::string(e.what()).find("remedy"), std::string::npos) << e.what();
  } catch (const NumericalError& e) {
    ++out.failed;
    EXPECT_FALSE(std::string(e.what()).empty());
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError or NumericalError: " << e.what() << "\n--- input ---\n"
                  << text;
  }
}

// Where the numbers of `text` are, as (offset, length).
std::vector<std::pair<std::size_t, std::size_t>> number_spots(const std::string& text) {
  static const std::regex number(R"((^|[^\w.])([-+]?[0-9]+\.?[0-9]*(e[-+]?[0-9]+)?)(?![\w.]))");
  std::vector<std::pair<std::size_t, std::size_t>> spots;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
       it != std::sregex_iterator(); ++it)
    spots.emplace_back(static_cast<std::size_t>(it->position(2)),
                       static_cast<std::size_t>(it->length(2)));
  return spots;
}

}  // namespace

TEST(RunFuzz, EveryNumberReplacedByAHostileValueEndsInAResultOrANamedError) {
  const EffectRegistry reg = builtin_effects();
  Outcome out;
  long long mutants = 0;
  for (const std::string* seed : {&kCoupled, &kDry, &kExplicit}) {
    SCOPED_TRACE(seed == &kCoupled ? "coupled" : seed == &kDry ? "dry" : "explicit");
    Outcome base;
    run_one(*seed, reg, base);
    ASSERT_EQ(base.ran, 1) << "the seed itself must run";
    for (const auto& [at, len] : number_spots(*seed)) {
      for (const std::string& v : kHostile) {
        std::string text = *seed;
        text.replace(at, len, v);
        run_one(text, reg, out);
        ++mutants;
      }
    }
  }
  // Then pairs of numbers, each hostile or scaled by 1e-3, 100 or -1 (values a typo makes),
  // drawn from a fixed seed. Not 1e3: 4 000 cells along a side run for seconds (their stencil
  // is built in HostileScenes.FineAndOffsetGridsBuildTheirStencils).
  std::mt19937_64 rng(20261218);
  const std::vector<double> scales = {1e-3, 100.0, -1.0};
  for (const std::string* seed : {&kCoupled, &kDry, &kExplicit}) {
    const auto spots = number_spots(*seed);
    for (int k = 0; k < 600; ++k) {
      std::size_t a = rng() % spots.size(), b = rng() % spots.size();
      if (a < b) std::swap(a, b);  // the later spot first, so that the earlier one's place holds
      std::string text = *seed;
      for (const std::size_t i : {a, b}) {
        const auto [at, len] = spots[i];
        const std::string old = text.substr(at, len);
        const std::string v = rng() % 2 ? kHostile[rng() % kHostile.size()]
                                        : fmt::format("{:g}", std::stod(old) * scales[rng() % 3]);
        text.replace(at, len, v);
        if (a == b) break;
      }
      run_one(text, reg, out);
      ++mutants;
    }
  }
  std::cout << "run fuzz: " << mutants << " mutants: " << out.ran << " ran, " << out.refused
            << " refused, " << out.failed << " stopped by a NumericalError\n";
  EXPECT_GT(mutants, 1500);
  EXPECT_GT(out.refused, mutants / 3);  // most hostile values are refused before running
}
