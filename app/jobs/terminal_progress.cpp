#include "app/jobs/terminal_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace dk {

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string progressText(const std::string& label, int done, int total, const std::string& unit,
                         double elapsed_s) {
  char text[160];
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
  if (done >= total)
    std::snprintf(text, sizeof text, "%s: %d/%d %s, %.1f %s/s, done in %.1f s", label.c_str(), done,
                  total, unit.c_str(), rate, unit.c_str(), elapsed_s);
  else if (done > 0)
    std::snprintf(text, sizeof text, "%s: %d/%d %s, %.1f %s/s, %.1f s left", label.c_str(), done,
                  total, unit.c_str(), rate, unit.c_str(), (total - done) / rate);
  else
    std::snprintf(text, sizeof text, "%s: 0/%d %s", label.c_str(), total, unit.c_str());
  return text;
}

ProgressLine::ProgressLine(std::ostream& out, bool enabled, std::string label, int total,
                           std::string unit)
    : out_(out),
      enabled_(enabled),
      label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(int done) {
  done_ = done;
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  // A terminal redrawn for every frame of a fast run costs more than the frames.
  if (printed_ && done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const std::string text = progressText(label_, done, total_, unit_,
                                        std::chrono::duration<double>(now - start_).count());
  out_ << '\r' << text << std::string(width_ > text.size() ? width_ - text.size() : 0, ' ')
       << std::flush;
  width_ = text.size();
  printed_ = true;
}

void ProgressLine::finish() {
  if (!enabled_) return;
  if (printed_) out_ << '\n' << std::flush;
  enabled_ = false;
}

}  // namespace dk
