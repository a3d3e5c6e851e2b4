#pragma once
// Full-step velocity estimate for velocity-dependent contact forces.
//
// Velocity Verlet evaluates forces after the drift, when the grains carry v(n+1/2). A damping
// force evaluated there lags by half a step, a first-order error (LIGGGHTS: e = 0.0492 for 0.051
// at dt = 1e-6 s). Since v(n+1/2) - v(n-1/2) = dt a(n), the estimate
//   v*(n+1) = v(n+1/2) + [v(n+1/2) - v(n-1/2)] / 2 = v(n+1/2) + dt/2 a(n)
// is second order and uses every force acting on the grain, not only the contact ones. The first
// evaluation after setup sees v(0) itself (full step) and the next one v(1/2) = v(0) + dt/2 a(0).
#include <cstdint>
#include <vector>

#include "common/Vec3.hpp"
#include "grains/GrainSet.hpp"

namespace bedshear {

class VelocityEstimate {
 public:
  // Forget the history: the next update() sees full-step velocities.
  void reset() { mode_ = 0; }
  bool first() const { return mode_ == 0; }

  // Computes v*, w* for the current velocities and remembers them for the next call.
  void update(const GrainSet& g) {
    const std::size_t n = g.size();
    if (v_prev_.size() != n) mode_ = 0;
    v_est_.resize(n);
    w_est_.resize(n);
    if (mode_ == 0) {
      v_est_.assign(g.velocity.begin(), g.velocity.end());
      w_est_.assign(g.omega.begin(), g.omega.end());
      v_prev_ = g.velocity;
      w_prev_ = g.omega;
      mode_ = 1;
      return;
    }
    const double c = mode_ == 1 ? 1.0 : 0.5;  // previous call saw v(0), else v(n-1/2)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 v = g.velocity[i], w = g.omega[i];
      v_est_[i] = v + c * (v - v_prev_[i]);
      w_est_[i] = w + c * (w - w_prev_[i]);
      v_prev_[i] = v;
      w_prev_[i] = w;
    }
    mode_ = 2;
  }

  const std::vector<Vec3>& velocity() const { return v_est_; }
  const std::vector<Vec3>& omega() const { return w_est_; }

  // Checkpoint state.
  int mode() const { return mode_; }
  const std::vector<Vec3>& v_prev() const { return v_prev_; }
  const std::vector<Vec3>& w_prev() const { return w_prev_; }
  void restore(int mode, std::vector<Vec3> v_prev, std::vector<Vec3> w_prev) {
    mode_ = mode;
    v_prev_ = std::move(v_prev);
    w_prev_ = std::move(w_prev);
  }

 private:
  int mode_ = 0;
  std::vector<Vec3> v_prev_, w_prev_, v_est_, w_est_;
};

}  // namespace bedshear
