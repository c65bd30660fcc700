// A progress line on a terminal: "turntable: 36/72 frames, 14.2 frames/s, 2.5 s left",
// rewritten in place; nothing at all when the stream is no terminal (logs stay clean).
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace dk {

/// True if stderr is a terminal.
bool stderrIsTerminal();

/// The text of one progress report: `done` of `total` `unit` after `elapsed_s` seconds, with the
/// rate and (before the end) the time left at that rate, or (at the end) the time taken.
std::string progressText(const std::string& label, int done, int total, const std::string& unit,
                         double elapsed_s);

/// Reports progress on one line of `out` (rewritten with '\r', at most ten times a second),
/// ended with a newline by finish() or the destructor. Does nothing unless `enabled`.
class ProgressLine {
 public:
  ProgressLine(std::ostream& out, bool enabled, std::string label, int total,
               std::string unit = "frames");
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();

  /// `done` of the total are finished.
  void update(int done);
  /// Prints the last state and ends the line; later calls do nothing.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  bool enabled_;
  std::string label_, unit_;
  int total_;
  int done_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
  bool printed_ = false;
  size_t width_ = 0;  // of the last line printed, to blank what a shorter one leaves
};

}  // namespace dk
