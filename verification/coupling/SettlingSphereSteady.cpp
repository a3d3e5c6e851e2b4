// Settling sphere to the box's steady state, two-way, with and without the self-induced velocity
// correction (drag key self_induced = balachandar2019).
//
// Uncorrected, the grain feels the liquid its own reaction sets moving: its speed rises above the
// drag law's terminal value for as long as the disturbance grows, i.e. until viscous diffusion
// has filled the box (its slowest mode, wavelength 12 d across the periodic sides, decays in
// 1 / (nu k^2) = 41 ms). Corrected, the drag sees the sampled velocity minus the grain's own
// disturbance: at 8 tau the grain has relaxed to its terminal speed (to e^-8) while its
// disturbance has diffused only sqrt(nu t) = 3.5 mm, far from the walls (22-26 mm), so the speed
// must be the law's (at the void fraction the grain sees): checked to 1 % with the Gaussian
// kernel resolved by the grid and not narrower than 1.5 d (sigma = max(cell, 1.5 d)), cell/grain
// 1, 2 and 4. Narrower, the disturbance ~ 1/s0 and with it the correction's error grow: sigma = d
// at cell/grain 1 gives -1.00 % (docs/coupling.md). Run on (full variant, 0.3 s; the quick one
// stops at 26 tau, cell/grain 2 and 4, and 1 for the checked variant), the corrected grain slows
// as the walls' hindrance builds up, as a sphere between walls should.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "verification/Report.hpp"
#include "verification/Timer.hpp"
#include "verification/coupling/SettlingRun.hpp"

namespace bedshear::verify {

using namespace settling;

namespace {

// The sample of `q` (speed or alpha) at time t: the last one at or before it.
double value_at(const SettlingResult& run, const std::vector<double>& q, double t) {
  double v = 0;
  for (std::size_t k = 0; k < run.t.size() && run.t[k] <= t + 1e-12; ++k) v = q[k];
  return v;
}
double speed_at(const SettlingResult& run, double t) {
  return value_at(run, run.v, t);
}

struct Series {
  std::string label;
  std::vector<double> t, ratio;  // v / v_t(law, alpha = 1)
};

void write_series(const std::string& dir, const std::vector<Series>& series) {
  if (dir.empty() || series.empty()) return;
  std::filesystem::create_directories(dir);
  std::ofstream out(std::filesystem::path(dir) / "settling_sphere_steady.series.csv");
  out << "t [ms]";
  for (const Series& s : series) out << "," << s.label;
  out << "\n";
  for (std::size_t k = 0; k < series.front().t.size(); ++k) {
    out << fmt::format("{:.6g}", 1e3 * series.front().t[k]);
    for (const Series& s : series) out << fmt::format(",{:.8g}", s.ratio[k]);
    out << "\n";
  }
}

}  // namespace

Settling two_way_run(const std::string& kernel, double ratio, double t_end, const std::string& corr,
                     double width) {
  Settling s;
  s.law = "difelice";
  s.two_way = true;
  s.kernel = kernel;
  s.cell_ratio = ratio;
  s.t_end = t_end;
  s.self_induced = corr;
  s.width = width;
  return s;
}

CaseResult settling_sphere_steady(const Options& opt) {
  Timer timer;
  CaseResult r;
  r.name = "settling_sphere_steady";
  r.summary =
      "The two-way settling sphere (Di Felice drag, box 12 d x 12 d periodic x 16 d between "
      "walls) run towards the box's steady state, without and with the self-induced velocity "
      "correction of Balachandar, Liu & Lakhote (2019), cell/grain 1, 2 and 4: the speed against "
      "time, and the corrected speed at 8 tau against the law's terminal velocity at the grain's "
      "void fraction.";
  const double tau = (kRhoP + 0.5 * kRhoF) * kD * kD / (18 * kMu);
  const double t_end = opt.quick ? 26 * tau : 0.3;
  const double own = law_terminal_velocity("difelice", 1.0);
  const std::string end_label = fmt::format("{:.3g} ms", t_end * 1e3);
  Table t(fmt::format("Two-way, Di Felice drag: v_p / v_t(law, alpha = 1) - 1 [%] against time, "
                      "v_t = {:.4f} mm/s, tau = {:.3f} ms",
                      own * 1e3, tau * 1e3),
          {"kernel", "cell/grain", "self_induced", "8 tau", "26 tau", "100 ms", end_label,
           "drift, last 10 % [% v_t/ms]", "alpha at grain (end)", "v_t(law, alpha) / v_t - 1 [%]",
           "error at 8 tau vs v_t(law, alpha at 8 tau) [%]", "wall [s]"});
  std::vector<Series> series;
  struct Variant {
    std::string kernel, corr;
    bool resolved;  // Gaussian sigma = max(cell, kMinResolvedWidth d) (else the kernel's default)
  };
  // The narrowest kernel, in grain diameters, at which the correction is checked (header).
  constexpr double kMinResolvedWidth = 1.5;
  const std::vector<Variant> variants{{"gaussian", "none", false},
                                      {"divided", "none", false},
                                      {"gaussian", "balachandar2019", false},
                                      {"divided", "balachandar2019", false},
                                      {"gaussian", "none", true},
                                      {"gaussian", "balachandar2019", true}};
  const std::vector<double> all_ratios{1, 2, 4};
  const std::vector<double> quick_ratios{2, 4};
  for (const Variant& var : variants) {
    const bool checked = var.resolved && var.corr != "none";
    for (double ratio : opt.quick && !checked ? quick_ratios : all_ratios) {
      const double width = var.resolved ? std::max(ratio, kMinResolvedWidth) : 0.0;
      const std::string kernel_label =
          var.resolved ? fmt::format("gaussian sigma={:g}d", width) : var.kernel;
      const SettlingResult run = settle(two_way_run(var.kernel, ratio, t_end, var.corr, width));
      const double v_end = run.v.back();
      const double drift = 100 * (v_end - speed_at(run, 0.9 * t_end)) / own / (0.1 * t_end * 1e3);
      const double at_alpha = law_terminal_velocity("difelice", run.alpha);
      const double v8 = speed_at(run, 8 * tau);
      const double at_alpha8 =
          law_terminal_velocity("difelice", value_at(run, run.alpha_t, 8 * tau));
      t.add_row({kernel_label, ratio, var.corr, 100 * (v8 / own - 1),
                 100 * (speed_at(run, 26 * tau) / own - 1),
                 t_end >= 0.1 ? Cell(100 * (speed_at(run, 0.1) / own - 1)) : Cell(std::string("-")),
                 100 * (v_end / own - 1), drift, run.alpha, 100 * (at_alpha / own - 1),
                 100 * (v8 / at_alpha8 - 1), run.wall});
      Series ser{fmt::format("{} {:g} {}", kernel_label, ratio, var.corr), {}, {}};
      for (std::size_t k = 9; k < run.t.size(); k += 10) {
        ser.t.push_back(run.t[k]);
        ser.ratio.push_back(run.v[k] / own);
      }
      series.push_back(std::move(ser));
      if (!std::isfinite(v_end))
        r.checks.push_back(
            {"run finite (" + kernel_label + ", " + var.corr + ")", 0, 1, 0, false, "-"});
      if (checked)
        r.checks.push_back(
            {fmt::format("corrected terminal velocity at 8 tau (gaussian sigma = max(cell, 1.5 d), "
                         "cell/grain {:g})",
                         ratio),
             v8, at_alpha8, 0.01, true, "root of K(v, alpha) v = (rho_p - rho_f) V g"});
    }
  }
  r.tables.push_back(t);
  write_series(opt.output_dir, series);
  r.wall_seconds = timer.seconds();
  return r;
}

}  // namespace bedshear::verify
