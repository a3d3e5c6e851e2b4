#include "io/Progress.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace bedshear {

namespace {
std::string duration(double s) {
  if (!(s >= 0) || s > 1e8) return "?";
  const long long t = static_cast<long long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}
}  // namespace

Progress::Progress(std::ostream& out, bool terminal, double end_time, double interval_seconds)
    : out_(out), terminal_(terminal), end_time_(end_time), interval_(interval_seconds) {}

void Progress::start(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  start_ = last_ = std::chrono::steady_clock::now();
  start_time_ = sys.clock.time;
  start_step_ = sys.clock.step;
}

void Progress::estimate(const System& sys, std::chrono::steady_clock::time_point now) {
  if (estimate_ == Estimate::waiting) {  // the end of the first fluid step
    estimate_ = Estimate::measuring;
    measure_from_ = now;
    measure_time_ = sys.clock.time;
    return;
  }
  const double wall = std::chrono::duration<double>(now - measure_from_).count();
  const double done = sys.clock.time - measure_time_;
  if (++measured_steps_ < 10 && wall < 2.0) return;
  estimate_ = Estimate::done;
  if (!(done > 0) || sys.clock.time >= end_time_) return;
  const double before = std::chrono::duration<double>(measure_from_ - start_).count();
  const double total = before + wall * (end_time_ - measure_time_) / done;
  if (terminal_) out_ << "\r\x1b[K";
  out_ << fmt::format("bedshear: estimated wall time of the run: {} (from {} fluid steps)\n",
                      duration(total), measured_steps_)
       << std::flush;
}

void Progress::observe(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  const auto now = std::chrono::steady_clock::now();
  if (estimate_ != Estimate::done) estimate(sys, now);
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  report(sys, false);
}

void Progress::finish(const System& sys, const std::vector<std::unique_ptr<Effect>>&) {
  report(sys, true);
}

void Progress::report(const System& sys, bool final) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double done = sys.clock.time - start_time_;
  const double rate = wall > 0 ? static_cast<double>(sys.clock.step - start_step_) / wall : 0;
  const double left = done > 0 ? wall * (end_time_ - sys.clock.time) / done : -1;
  const double pct = end_time_ > 0 ? 100.0 * std::min(1.0, sys.clock.time / end_time_) : 100.0;
  const std::string line = fmt::format(
      "t = {:.6g} s / {:.6g} s ({:5.1f} %)  {:.3g} steps/s  elapsed {}  left {}", sys.clock.time,
      end_time_, pct, rate, duration(wall), final ? "0s" : duration(left));
  if (terminal_)
    out_ << "\r" << line << "\x1b[K" << (final ? "\n" : "") << std::flush;
  else
    out_ << line << "\n" << std::flush;
}

}  // namespace bedshear
