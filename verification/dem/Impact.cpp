#include "verification/dem/Impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/Error.hpp"
#include "dem/DemSimulation.hpp"
#include "dem/HertzMindlin.hpp"
#include "verification/Timer.hpp"

namespace bedshear::verify {

HertzReference hertz_reference(const ImpactSetup& s) {
  const Material& m = s.material;
  const double r = 0.5 * s.diameter;
  const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  HertzReference h{};
  if (!s.wall) {
    h.E_star =
        effective_youngs(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus, m.poisson_ratio);
    h.r_eff = 0.5 * r;
    h.m_eff = 0.5 * mass;
  } else {
    h.E_star = s.wall_convention == "rigid"
                   ? m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio)
                   : effective_youngs(m.youngs_modulus, m.poisson_ratio, m.youngs_modulus,
                                      m.poisson_ratio);
    h.r_eff = r;
    h.m_eff = mass;
  }
  const double v = s.speed;
  h.overlap_max = std::pow(15 * h.m_eff * v * v / (16 * h.E_star * std::sqrt(h.r_eff)), 0.4);
  h.force_max = 4.0 / 3.0 * h.E_star * std::sqrt(h.r_eff) * std::pow(h.overlap_max, 1.5);
  // t_c = 2 (delta_max / v) int_0^1 (1 - x^(5/2))^(-1/2) dx = (4/5) B(2/5, 1/2) delta_max / v;
  // the constant's customary 2.9432 is short by 2.6e-5, more than the finest steps' error.
  const double c = 0.8 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);  // 2.943275...
  h.contact_time = c * h.overlap_max / v;
  return h;
}

ImpactResult run_impact(const ImpactSetup& s) {
  Timer timer;
  const double r = 0.5 * s.diameter;
  Domain d;
  d.lo = {-0.05, -0.05, s.wall ? 0.0 : -0.05};
  d.hi = {0.05, 0.05, 0.05};
  d.periodic[0] = d.periodic[1] = d.periodic[2] = false;
  d.lid = false;
  System sys = single_material_system(s.material, d, s.dt);
  if (s.wall) {
    sys.grains.add(0, {0, 0, r + s.gap}, s.diameter, s.material.density, 0,
                   {s.tangential, 0, -s.speed});
  } else {
    const double h = r + 0.5 * s.gap;
    sys.grains.add(0, {-h, 0, 0}, s.diameter, s.material.density, 0, {0.5 * s.speed, 0, 0});
    sys.grains.add(1, {h, 0, 0}, s.diameter, s.material.density, 0, {-0.5 * s.speed, 0, 0});
  }
  DemOptions opt;
  opt.tensile = s.tensile;
  opt.walls = s.wall;
  opt.wall_convention = s.wall_convention;
  opt.max_impact_speed = std::max(1.0, 1.5 * s.speed);
  Simulation sim = make_dem_simulation(std::move(sys), opt);
  sim.initialise();
  const HertzReference ref = hertz_reference(s);
  const GrainSet& g = sim.system().grains;

  auto overlap = [&] {
    return s.wall ? r - g.position[0].z : 2 * r - (g.position[1].x - g.position[0].x);
  };
  auto normal_force = [&] { return s.wall ? g.force[0].z : -g.force[0].x; };
  ImpactResult out;
  out.energy_in = g.kinetic_energy();
  double prev = overlap(), prev_t = 0;
  double t_start = -1, t_end = -1;
  double d_m1 = -1, d_m2 = -1, f_m1 = 0, f_m2 = 0;  // the two previous samples (peak fits)
  const long long max_steps = static_cast<long long>(20 * ref.contact_time / s.dt) + 1000;
  for (long long k = 0; k < max_steps; ++k) {
    sim.step();
    const double t = sim.system().clock.time;
    const double dl = overlap(), f = normal_force();
    if (!std::isfinite(dl) || !std::isfinite(f)) throw NumericalError("impact: non-finite state");
    const double elastic =
        dl > 0 ? 8.0 / 15.0 * ref.E_star * std::sqrt(ref.r_eff) * std::pow(dl, 2.5) : 0.0;
    out.energy_max = std::max(out.energy_max, g.kinetic_energy() + elastic);
    if (prev <= 0 && dl > 0 && t_start < 0) t_start = prev_t + (t - prev_t) * (-prev) / (dl - prev);
    // Peak: parabola through the three samples around the largest one.
    if (d_m1 > d_m2 && d_m1 >= dl && d_m2 > -1 && d_m1 > 0) {
      const double den = d_m2 - 2 * d_m1 + dl;
      const double u = den != 0 ? 0.5 * (d_m2 - dl) / den : 0.0;
      out.overlap_max = std::max(out.overlap_max, d_m1 - 0.25 * (d_m2 - dl) * u);
      const double fden = f_m2 - 2 * f_m1 + f;
      const double uf = fden != 0 ? 0.5 * (f_m2 - f) / fden : 0.0;
      out.force_max = std::max(out.force_max, f_m1 - 0.25 * (f_m2 - f) * uf);
    }
    if (prev > 0 && dl <= 0 && t_start >= 0) {
      t_end = prev_t + (t - prev_t) * prev / (prev - dl);
      out.steps = k + 1;
      break;
    }
    d_m2 = d_m1;
    f_m2 = f_m1;
    d_m1 = dl;
    f_m1 = f;
    prev = dl;
    prev_t = t;
  }
  if (t_end < 0) throw NumericalError("impact: the contact did not end");
  // A few more steps of free flight (forces are zero once apart; clipped contacts may have
  // ended earlier, kept ones end here).
  for (int k = 0; k < 3; ++k) sim.step();
  out.contact_time = t_end - t_start;
  if (s.wall) {
    out.e_normal = g.velocity[0].z / s.speed;
    out.e_tangential = s.tangential != 0 ? g.velocity[0].x / s.tangential : 0.0;
    out.spin = g.omega[0].y;
  } else {
    out.e_normal = (g.velocity[1].x - g.velocity[0].x) / s.speed;
  }
  out.wall_seconds = timer.seconds();
  return out;
}

}  // namespace bedshear::verify
