#pragma once
// Self-induced velocity correction after Balachandar, Liu & Lakhote (2019), "Self-induced
// velocity correction for improved drag estimation in Euler-Lagrange point-particle
// simulations", J. Comput. Phys. 376 (2019).
//
// A point-particle grain pushes the liquid with f = -F_d spread over its kernel, and the liquid
// velocity sampled at the grain then holds the grain's own disturbance; a drag law is written for
// the undisturbed velocity. As in the paper, the disturbance is taken as the unsteady Stokes
// response of the liquid to the grain's past forces spread as a Gaussian and sampled with it:
//   u_self(t) = 2 / (3 rho_f alpha) * Int_0^t f(t') [2 pi (s0^2 + 2 nu (t - t'))]^(-3/2) dt',
// the heat kernel of the spread force (variance s0^2 + 2 nu t per axis) at its centre, times 2/3,
// the solenoidal part of an isotropic field at its centre; alpha because model A's liquid
// momentum is alpha rho u. Its steady limit is the regularised Stokeslet
// u_self = f sqrt(2/pi) / (6 pi mu alpha s0), the filtered Stokeslet on which the steady
// correction of Ireland & Desjardins (J. Comput. Phys. 338, 2017) also rests.
// The drag then uses u_f - u_self.
//
// s0^2, per axis, is the variance of the relative position of spreading and sampling: twice that
// of the grain's weights about its centre, the cell centres' spread plus a cell's own
// (dx^2 + dy^2 + dz^2) / 36 (each cell a top-hat; spread_variance()). So the width follows any
// kernel, the bound and the grid.
//
// The memory kernel (1 + t/t_s)^(-3/2), t_s = s0^2 / (2 nu), is a sum of exponentials,
// (1 + x)^(-3/2) = Int lambda^(1/2) e^(-lambda (1 + x)) dlambda / Gamma(3/2), by the trapezoidal
// rule in ln(lambda); each grain keeps one vector per mode, advanced exactly over an interval of
// constant force, so the history costs no memory growth and restarts bit for bit.
//
// Limits: creeping flow (Re_p below about 1; no Oseen correction), the force of the drag only (the
// added-mass reaction is transient), the disturbance centred on the grain's current position
// (it moves v t_s, a small fraction of s0 at Re_p < 1), and the liquid is unbounded: walls and
// periodic images of the disturbance stay in the sampled velocity, as they physically should.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "common/Vec3.hpp"
#include "coupling/GrainWeights.hpp"
#include "grains/Permutation.hpp"
#include "mesh/Grid.hpp"
#include "sim/Archive.hpp"

namespace bedshear {

class SelfInducedBalachandar2019 {
 public:
  SelfInducedBalachandar2019();

  void resize(std::size_t grains);
  // Grain i pushed the liquid with force f (N) over the last dt (s); s2 = s0^2 (m^2).
  void advance(std::size_t i, const Vec3& f, double dt, double s2, double nu);
  // Its own disturbance at the grain now, m/s.
  Vec3 velocity(std::size_t i, double s2, double rho, double alpha) const;

  void save(StateWriter& w, const std::string& prefix) const;
  void load(const StateReader& r, const std::string& prefix);
  void reorder(const Permutation& p);

  // The memory kernel's exponential sum: (1 + x)^(-3/2) ~ sum_j a_j exp(-b_j x).
  const std::vector<double>& amplitudes() const { return a_; }
  const std::vector<double>& rates() const { return b_; }

 private:
  std::vector<double> a_, b_;
  std::vector<Vec3> modes_;  // grains x modes: Int f(t') exp(-b_j (t - t') / t_s) dt', N s
};

// s0^2 of grain i at x: twice the variance per axis of its weights about x (periodic sides
// wrapped), each cell a top-hat.
double spread_variance(const GrainWeights& w, std::size_t i, const Vec3& x, const Grid& grid);

// Scene names of the corrections, "none" (the default) first.
const std::vector<std::string>& self_induced_names();
// Null for "none"; throws InputError naming `where` for an unknown name.
std::unique_ptr<SelfInducedBalachandar2019> make_self_induced(
    const std::string& name, const std::string& where = "drag.self_induced");

}  // namespace bedshear
