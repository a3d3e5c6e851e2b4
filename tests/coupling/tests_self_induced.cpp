// The self-induced velocity model (SelfInducedBalachandar2019) against its analytic forms: the
// memory kernel's exponential sum against (1 + x)^(-3/2), the response to a constant force
// against the closed-form integral and its steady limit, the regularised Stokeslet
// f sqrt(2/pi) / (6 pi mu alpha s0), and the width of a grain's weights.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "coupling/SelfInducedBalachandar2019.hpp"
#include "effects/Registry.hpp"
#include "scene/Build.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"

namespace bedshear {
namespace {

TEST(SelfInducedBalachandar2019, KernelSum) {
  const SelfInducedBalachandar2019 m;
  const auto& a = m.amplitudes();
  const auto& b = m.rates();
  double integral = 0;
  for (std::size_t j = 0; j < a.size(); ++j) integral += a[j] / b[j];
  EXPECT_NEAR(integral, 2.0, 2 * 1e-5);  // Int_0^inf (1 + x)^(-3/2) dx = 2
  for (double x = 0; x < 1e8; x = x == 0 ? 1e-3 : 3 * x) {
    double s = 0;
    for (std::size_t j = 0; j < a.size(); ++j) s += a[j] * std::exp(-b[j] * x);
    EXPECT_NEAR(s * std::pow(1 + x, 1.5), 1.0, 2e-4) << "x = " << x;
  }
}

TEST(SelfInducedBalachandar2019, ConstantForceFollowsTheClosedForm) {
  // u(t) = 2 / (3 rho alpha) (2 pi s2)^(-3/2) f 2 t_s (1 - (1 + t / t_s)^(-1/2)).
  const double rho = 931, mu = 0.651, nu = mu / rho, alpha = 0.9, s2 = 2.25e-6;
  const double ts = s2 / (2 * nu);
  const Vec3 f{0, 0, -1e-3};
  SelfInducedBalachandar2019 m;
  m.resize(2);
  const double g0 = std::pow(2 * std::numbers::pi * s2, -1.5);
  double t = 0;
  for (double t_check : {0.1 * ts, ts, 10 * ts, 1e3 * ts}) {
    const double dt = ts / 100;  // many short intervals ...
    while (t < t_check - 1e-12 * ts) {
      m.advance(0, f, dt, s2, nu);
      t += dt;
    }
    const double exact =
        2.0 / (3 * rho * alpha) * g0 * f.z * 2 * ts * (1 - 1 / std::sqrt(1 + t / ts));
    EXPECT_NEAR(m.velocity(0, s2, rho, alpha).z / exact, 1.0, 2e-4) << "t / t_s = " << t / ts;
  }
  // ... or one long one: exact for a constant force, so the same within the kernel's accuracy.
  m.advance(1, f, 1e8 * ts, s2, nu);
  const double stokeslet =
      f.z * std::sqrt(2 / std::numbers::pi) / (6 * std::numbers::pi * mu * alpha * std::sqrt(s2));
  EXPECT_NEAR(m.velocity(1, s2, rho, alpha).z / stokeslet, 1 - 1 / std::sqrt(1 + 1e8), 2e-4);
  // Grain 0 kept its own history.
  EXPECT_GT(std::abs(m.velocity(0, s2, rho, alpha).z), 0.0);
}

TEST(SelfInducedBalachandar2019, SpreadVarianceOfCellsAndTopHats) {
  const Grid grid = Grid::box({0, 0, 0}, {0.01, 0.01, 0.01}, 10, 10, 10, 1.0, true);
  const double h = 0.001;
  GrainWeights w;
  // Whole grain in one cell at its centre: twice a cube top-hat's h^2 / 12.
  w.append({grid.index(4, 4, 4)}, {1.0});
  EXPECT_NEAR(spread_variance(w, 0, grid.centre(4, 4, 4), grid), h * h / 6, 1e-15);
  // Halves in two cells across the periodic side in x, grain on the side: offsets h / 2.
  w.append({grid.index(0, 4, 4), grid.index(9, 4, 4)}, {0.5, 0.5});
  const Vec3 x{0, grid.centre(0, 4, 4).y, grid.centre(0, 4, 4).z};
  EXPECT_NEAR(spread_variance(w, 1, x, grid), 2 * (0.25 * h * h / 3 + h * h / 12), 1e-15);
}

TEST(SelfInducedBalachandar2019, UnknownNameNamesTheKey) {
  EXPECT_EQ(make_self_induced("none"), nullptr);
  EXPECT_NE(make_self_induced("balachandar2019"), nullptr);
  const std::string msg = test::message_of([] { (void)make_self_induced("balachandar"); });
  EXPECT_TRUE(test::has(msg, "drag.self_induced")) << msg;
  EXPECT_TRUE(test::has(msg, "balachandar2019")) << msg;
}

// The correction is for isolated or dilute grains: a scene that asks for it in a bed is warned,
// naming the key and the remedy; a lone grain is not.
TEST(SelfInducedBalachandar2019, BuildingItIntoABedWarns) {
  auto warnings_for = [](const std::string& positions) {
    const std::string text = R"(
[domain]
size = [0.009, 0.009, 0.02]
periodic_x = true
periodic_y = true
[[materials]]
name = "glass"
[[grains]]
species = "s"
material = "glass"
positions = )" + positions + R"(
diameters = [3e-3]
[effects.gravity]
[effects.contacts]
[effects.walls]
[effects.fluid]
cells = [3, 3, 6]
[effects.void_fraction]
kernel = "gaussian"
[effects.drag]
self_induced = "balachandar2019"
[run]
dt = 1e-6
coupling_interval = 10
end_time = 1e-5
)";
    const auto reg = builtin_effects();
    std::vector<std::string> warnings;
    build_simulation(parse_scene(text, "scene.toml", reg), reg, warnings);
    std::string all;
    for (const auto& w : warnings) all += w + "\n";
    return all;
  };
  std::string layer = "[";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      layer += fmt::format("{}[{}, {}, 0.0016]", layer.size() > 1 ? ", " : "", 0.0015 + 0.003 * i,
                           0.0015 + 0.003 * j);
  layer += "]";
  // 9 grains of 3 mm in the lowest 6 mm of a 9 x 9 mm box: phi = 9 (4/3) pi 1.5^3 / 486 = 0.26.
  const std::string bed = warnings_for(layer);
  EXPECT_NE(bed.find("[effects.drag]"), std::string::npos) << bed;
  EXPECT_NE(bed.find("phi = 0.26"), std::string::npos) << bed;
  EXPECT_NE(bed.find("self_induced = \"none\""), std::string::npos) << bed;
  EXPECT_EQ(warnings_for("[[0.0045, 0.0045, 0.01]]").find("self_induced"), std::string::npos);
}

}  // namespace
}  // namespace bedshear
