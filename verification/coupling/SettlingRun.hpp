#pragma once
// One 3 mm glass grain settling from rest in the paper's liquid (rho_f = 931 kg/m^3,
// mu = 0.651 Pa s), DEM step 1e-6 s, 100 per fluid step: the run shared by the settling cases.
// One-way runs use a small box; two-way runs a box 12 d wide (periodic) and 16 d tall between
// walls, the grain starting at 0.55 of the height.
#include <string>
#include <vector>

namespace bedshear::verify {

namespace settling {
constexpr double kD = 0.003, kRhoP = 2500, kRhoF = 931, kMu = 0.651, kG = 9.81;
constexpr double kWidth = 12, kHeight = 16;  // two-way box, in grain diameters
}  // namespace settling

struct Settling {
  std::string law = "stokes";
  bool two_way = false;
  std::string kernel;     // "" for no void-fraction effect (alpha = 1)
  double width = 0;       // gaussian: sigma in grain diameters (0: the key's default)
  double cell_ratio = 2;  // cell size / grain diameter (two-way)
  double t_end = 0.02;
  std::string self_induced = "none";  // the drag's self-induced velocity correction
};

struct SettlingResult {
  std::vector<double> t, v;     // downward speed, m/s
  std::vector<double> alpha_t;  // void fraction at the grain at each t (two-way runs)
  double alpha = 1;             // void fraction at the grain at the end
  double slip_fluid = 0;        // downward liquid velocity at the grain at the end, m/s
  double wall = 0;
  int cells = 0;
};

SettlingResult settle(const Settling& s);

// Terminal velocity of the law at alpha: K(v) v = (rho_p - rho_f) V g, by bisection.
double law_terminal_velocity(const std::string& law, double alpha);

}  // namespace bedshear::verify
