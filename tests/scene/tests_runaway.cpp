// NaN and runaway are detected, not written: starting states that would produce them are
// refused when the scene is built, and a run that produces them stops with a NumericalError
// naming the grain and the time before any observer writes the state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "effects/Registry.hpp"
#include "fluid/SolverFailure.hpp"
#include "io/RunOutput.hpp"
#include "io/Snapshot.hpp"
#include "scene/Build.hpp"
#include "scene/Fingerprint.hpp"
#include "scene/SceneReader.hpp"
#include "tests/Messages.hpp"
#include "tests/TwoGrains.hpp"

using namespace bedshear;
using test::has;
namespace fs = std::filesystem;

namespace {

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string build_error(const std::string& text) {
  return test::message_of([&] { test::build_scene(text); });
}

const std::string kPositions = "[[0.005, 0.005, 0.0015], [0.005, 0.005, 0.0045]]";

}  // namespace

TEST(Runaway, TouchingGrainsBuild) {
  EXPECT_EQ(build_error(test::kTwoGrains), "");
}

TEST(Runaway, CoincidentCentresAreRefused) {
  const std::string m = build_error(
      replaced(test::kTwoGrains, kPositions, "[[0.005, 0.005, 0.005], [0.005, 0.005, 0.005]]"));
  EXPECT_TRUE(has(m, "grains 0 and 1 are at the same centre")) << m;
  // x = 0 and x = L are one place on the periodic axis.
  const std::string p = build_error(
      replaced(test::kTwoGrains, kPositions, "[[0.0, 0.005, 0.005], [0.01, 0.005, 0.005]]"));
  EXPECT_TRUE(has(p, "grains 0 and 1 are at the same centre")) << p;
}

TEST(Runaway, LargeOverlapsAreRefused) {
  // Centres 0.03 mm apart: 99 % of the contact distance, (3 - 0.03) / 1.5 = 1.98 radii.
  const std::string m = build_error(
      replaced(test::kTwoGrains, kPositions, "[[0.005, 0.005, 0.005], [0.005, 0.005, 0.00503]]"));
  EXPECT_TRUE(has(m, "grains 0 and 1 overlap by 1.98 of the smaller radius")) << m;
  // 5 % of the radius (centres 2.925 mm apart) is a contact like any other.
  EXPECT_EQ(build_error(replaced(test::kTwoGrains, kPositions,
                                 "[[0.005, 0.005, 0.005], [0.005, 0.005, 0.007925]]")),
            "");
  // A grain centred on the floor.
  const std::string w = build_error(
      replaced(test::kTwoGrains, kPositions, "[[0.005, 0.005, 0.0], [0.005, 0.005, 0.01]]"));
  EXPECT_TRUE(has(w, "grain 0 (radius 0.0015 m) overlaps the wall along z by 1 of its radius"))
      << w;
}

TEST(Runaway, StabilityBoundThatOverflowsIsRefused) {
  for (const char* extra : {"youngs_modulus = 1e308", "density = 5e-324"}) {
    const std::string m = build_error(
        replaced(test::kTwoGrains, "name = \"glass\"", std::string("name = \"glass\"\n") + extra));
    EXPECT_TRUE(has(m, "the stability bound of the time step is not a number one can step with"))
        << extra << ": " << m;
  }
  const std::string v = build_error(
      replaced(test::kTwoGrains, "[effects.walls]", "[effects.walls]\nmax_impact_speed = 1e300"));
  EXPECT_TRUE(has(v, "not a number one can step with")) << v;
  // Poisson's ratio -1 makes the shear modulus infinite: outside the bounds now.
  const std::string p = build_error(
      replaced(test::kTwoGrains, "name = \"glass\"", "name = \"glass\"\npoisson_ratio = -1"));
  EXPECT_TRUE(has(p, "out of bounds (-1, 0.5)")) << p;
}

TEST(Runaway, GrainsStartingFasterThanTheStepWasCheckedForAreRefused) {
  // The refused step bound is a head-on impact at max_impact_speed (1 m/s by default): a grain
  // thrown at 5 m/s may hit harder than that. Held grains do not move and are not counted.
  const std::string fast = replaced(test::kTwoGrains, "diameters = [3e-3]",
                                    "diameters = [3e-3]\nvelocities = [[0, 0, 0], [3.0, 0, -4.0]]");
  const std::string m = build_error(fast);
  EXPECT_TRUE(has(m, "contacts.max_impact_speed")) << m;
  EXPECT_TRUE(has(m, "grain 1 starts at 5 m/s, above max_impact_speed = 1 m/s")) << m;
  EXPECT_TRUE(has(m, "raise max_impact_speed to 5 m/s or more")) << m;
  // Raised for the grains, the walls' own bound still refuses.
  const std::string walls =
      build_error(replaced(fast, "[effects.contacts]", "[effects.contacts]\nmax_impact_speed = 6"));
  EXPECT_TRUE(has(walls, "walls.max_impact_speed")) << walls;
  EXPECT_EQ(build_error(replaced(
                replaced(fast, "[effects.contacts]", "[effects.contacts]\nmax_impact_speed = 6"),
                "[effects.walls]", "[effects.walls]\nmax_impact_speed = 6")),
            "");
}

TEST(Runaway, RunStopsBeforeWritingANonFiniteOrEscapedState) {
  struct Case {
    std::string gravity;
    std::string expected;
  };
  for (const Case& c :
       std::vector<Case>{{"-1e12", "grain 0 left the box through the lower wall along z"},
                         {"-1e300", "grain 0 is no longer finite"}}) {
    SCOPED_TRACE(c.gravity);
    const fs::path dir =
        fs::temp_directory_path() / ("bedshear_runaway_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string text = replaced(test::kTwoGrains, "[effects.gravity]",
                                      "[effects.gravity]\ng = [0.0, 0.0, " + c.gravity + "]");
    Scene scene = parse_scene(text, "scene.toml", builtin_effects());
    scene.output.folder = dir.string();
    auto sim = test::build_scene(text);
    RunOutput out(scene.output, scene_record(scene), *sim);
    const std::string m =
        test::message_of<NumericalError>([&] { sim->run(scene.run.end_time, 1000, {&out}); });
    EXPECT_TRUE(has(m, c.expected)) << m;
    EXPECT_TRUE(has(m, "at t = 1e-05 s (step 10)")) << m;
    // Only the good state at t = 0 was written, and it reads (finite values are checked).
    const auto files = list_snapshots(dir.string());
    ASSERT_EQ(files.size(), 1u);
    EXPECT_NO_THROW(read_snapshot(files[0]));
    EXPECT_FALSE(fs::exists(dir / "checkpoint.h5"));
    fs::remove_all(dir);
  }
}

TEST(Runaway, SolverFailureNamesTheStepAndWhatToTry) {
  // The lid at 1e6 m/s crosses 4000 cells of 2.5 mm per fluid step of 1e-5 s: ARKODE's Newton
  // iteration fails, and the message names lid_velocity (an input error).
  std::string text = replaced(test::kTwoGrains, "size = [0.01, 0.01, 0.02]",
                              "size = [0.01, 0.01, 0.02]\nlid_velocity = [[0.0, 1e6]]");
  text = replaced(text, "[run]", "[effects.fluid]\ncells = [4, 4, 8]\n[run]");
  auto sim = test::build_scene(text);
  const std::string m = test::message_of([&] { sim->run(2e-4, 1000, {}); });
  EXPECT_TRUE(
      has(m, "[domain] key 'lid_velocity': the liquid solver failed in the fluid step from t ="))
      << m;
  EXPECT_TRUE(has(m, "crosses 4e+03 cells of 0.0025 m in one fluid step of 1e-05 s")) << m;
  EXPECT_TRUE(has(m, "remedy: lower the lid velocity")) << m;

  // The same failure with a lid that crosses less than one cell: a numerical error with the
  // settings to try.
  System& sys = sim->system();
  sys.domain.lid_schedule.u = {0.1};
  const std::string n = test::message_of<NumericalError>([&] {
    report_solver_failure(sys, 1e-5, {"euler", "fixed"}, "ARKODE's words");
  });
  EXPECT_TRUE(has(n, "try: a smaller [run] coupling_interval or dt")) << n;
  EXPECT_TRUE(has(n, "integrator = \"adaptive\" (now \"fixed\")")) << n;
  EXPECT_TRUE(has(n, "method = \"ark324\" (now \"euler\")")) << n;
  EXPECT_TRUE(has(n, "solver: ARKODE's words")) << n;
  // An adaptive integrator that failed is not told to take smaller steps again.
  const std::string a = test::message_of<NumericalError>([&] {
    report_solver_failure(sys, 1e-4, {"ark324", "adaptive"}, "ARK_TOO_MUCH_WORK");
  });
  EXPECT_TRUE(has(a, "integrator = \"fixed\" (now \"adaptive\"), or looser rtol and atol")) << a;
  EXPECT_FALSE(has(a, "integrator = \"adaptive\"")) << a;
  EXPECT_FALSE(has(a, "method = \"ark324\" (now")) << a;
  EXPECT_TRUE(has(a, "the snapshots and the checkpoint written before it stay")) << a;
  // A liquid 1e7 times denser than glass: the densities are named, not the step.
  sys.fluid->density = 2.5e10;
  const std::string d = test::message_of<NumericalError>([&] {
    report_solver_failure(sys, 1e-4, {"ark324", "fixed"}, "not finite");
  });
  EXPECT_TRUE(has(d,
                  "likely cause: the liquid's density, 2.5e+10 kg/m^3, against the grains' "
                  "2500 to 2500 kg/m^3"))
      << d;
  EXPECT_TRUE(has(d, "try: [effects.fluid] density within a factor 1e+06")) << d;
  EXPECT_FALSE(has(d, "coupling_interval")) << d;
}

TEST(Runaway, DragTooStiffForTheStepIsRefused) {
  // viscosity = 1e9 Pa s: K = 3 pi mu d = 2.83e7 N s/m for a 3 mm grain of m = 3.53e-5 kg, so
  // m/K = 1.25e-12 s and the explicit step is unstable above 2.5e-12 s.
  const std::string text = replaced(test::kTwoGrains, "[run]",
                                    "[effects.fluid]\ncells = [4, 4, 8]\nviscosity = "
                                    "1e9\n[effects.drag]\nlaw = \"stokes\"\n[run]");
  const std::string m = build_error(text);
  EXPECT_TRUE(has(m, "[run] key 'dt'")) << m;
  EXPECT_TRUE(has(m, "above the stability bound 2.5e-12 s (drag:")) << m;
  EXPECT_TRUE(has(m, "viscosity 1e+09 Pa s")) << m;
}

TEST(Runaway, WallsAloneRefuseTooLargeAStep) {
  // One grain on the floor, walls and no grain-grain contacts: the walls' bound alone decides. A
  // 3 mm glass grain hitting a wall at 1 m/s is unstable above a few 1e-7 s, far below 1e-4 s.
  for (const std::string convention : {"half_space", "rigid"}) {
    std::string text = replaced(test::kTwoGrains, kPositions, "[[0.005, 0.005, 0.0015]]");
    text = replaced(text, "[effects.contacts]\n", "");
    text =
        replaced(text, "[effects.walls]", "[effects.walls]\nconvention = \"" + convention + "\"");
    EXPECT_NO_THROW(test::build_scene(text)) << convention;
    const std::string m = build_error(replaced(text, "dt = 1e-6", "dt = 1e-4"));
    EXPECT_TRUE(has(m, "[run] key 'dt': dt = 0.0001 s is above the stability bound")) << m;
    EXPECT_TRUE(has(m, "(walls: 20 % of the Rayleigh time of the smallest grain (d = 3 mm)")) << m;
    EXPECT_TRUE(has(m, "remedy: choose dt <=")) << m;
  }
}

TEST(Runaway, LiquidInABoxWalledInXNamesTheKey) {
  std::string text = replaced(test::kTwoGrains, "size = [0.01, 0.01, 0.02]",
                              "size = [0.01, 0.01, 0.02]\nperiodic_x = false");
  text = replaced(text, "[run]", "[effects.fluid]\ncells = [4, 4, 8]\n[run]");
  const std::string m = build_error(text);
  EXPECT_TRUE(has(m, "the liquid needs a domain periodic in x and walled in z")) << m;
  EXPECT_TRUE(has(m, "remedy: set [domain] periodic_x = true")) << m;
}
