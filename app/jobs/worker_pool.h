// Runs independent jobs in forked worker processes. Processes rather than threads: the GL
// renderer is not thread-safe and keeps per-process state (one context, function pointers),
// and a worker that crashes takes only its current job with it.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dk {

/// The job indices a worker takes, one at a time, from a pipe shared by all workers (a read of
/// one index is atomic, so every index goes to exactly one worker).
class WorkQueue {
 public:
  explicit WorkQueue(int read_fd) : fd_(read_fd) {}
  /// The next job index, or nothing when every job has been taken.
  std::optional<size_t> next();

 private:
  int fd_;
};

/// Forks min(jobs, count) workers; each runs `worker_main(queue, worker)` (worker = 0, 1, ...)
/// and exits 0 when it returns, 1 when it throws. A worker that dies while jobs are left is
/// replaced (up to `count` times in all), so that a job that crashes its worker costs only
/// itself. The caller must not have started threads (OpenMP, GL) nor have other children:
/// a forked child gets only the calling thread, and ended children are reaped with
/// waitpid(-1). Returns one line for each worker that did not exit 0 ("worker 1 killed by
/// signal 9"). Throws std::runtime_error when the pipe or a process cannot be made.
std::vector<std::string> runInWorkers(size_t count, int jobs,
                                      const std::function<void(WorkQueue&, int)>& worker_main);

}  // namespace dk
