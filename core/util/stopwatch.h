// Wall-clock time of a stage, for the timings every result reports.
#pragma once

#include <chrono>

namespace dk {

/// Milliseconds of wall-clock time since it was made or last restarted (steady clock).
class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  /// Milliseconds since the start.
  double ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }
  /// Milliseconds since the start, and starts again.
  double lapMs() {
    const double elapsed = ms();
    start_ = Clock::now();
    return elapsed;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace dk
