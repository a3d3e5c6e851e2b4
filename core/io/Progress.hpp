#pragma once
// Progress of a long run: simulated time, steps per second and the time left. On a terminal
// one line is redrawn in place; otherwise (a log file, CI) plain lines every interval. Once,
// early, the estimated wall time of the whole run, measured on the steps after the first (whose
// set-up, the first neighbour list and solver factorisations, is not representative).
#include <chrono>
#include <ostream>

#include "sim/Simulation.hpp"

namespace bedshear {

class Progress final : public Observer {
 public:
  Progress(std::ostream& out, bool terminal, double end_time, double interval_seconds);
  void start(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void observe(const System&, const std::vector<std::unique_ptr<Effect>>&) override;
  void finish(const System&, const std::vector<std::unique_ptr<Effect>>&) override;

 private:
  void report(const System&, bool final);
  void estimate(const System&, std::chrono::steady_clock::time_point now);
  std::ostream& out_;
  bool terminal_;
  double end_time_, interval_;
  std::chrono::steady_clock::time_point start_, last_;
  double start_time_ = 0;
  long long start_step_ = 0;
  enum class Estimate { waiting, measuring, done } estimate_ = Estimate::waiting;
  std::chrono::steady_clock::time_point measure_from_;
  double measure_time_ = 0;
  int measured_steps_ = 0;
};

}  // namespace bedshear
