#include "app/jobs/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <stdexcept>

namespace dk {

std::optional<size_t> WorkQueue::next() {
  std::uint64_t index = 0;
  ssize_t got = 0;
  do {
    got = ::read(fd_, &index, sizeof index);
  } while (got < 0 && errno == EINTR);
  // Writes of 8 bytes are atomic on a pipe (<= PIPE_BUF), so a short read cannot happen.
  if (got != static_cast<ssize_t>(sizeof index)) return std::nullopt;
  return static_cast<size_t>(index);
}

namespace {

[[noreturn]] void runChild(int read_fd, int write_fd, int worker, pid_t parent,
                           const std::function<void(WorkQueue&, int)>& worker_main) {
  if (write_fd >= 0) ::close(write_fd);
  ::signal(SIGPIPE, SIG_DFL);
  // A worker outliving a killed parent would go on taking queued jobs while a rerun starts.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  int code = 0;
  try {
    WorkQueue queue(read_fd);
    worker_main(queue, worker);
  } catch (const std::exception& e) {
    std::cerr << "dkgrasp: worker " << worker << ": " << e.what() << "\n";
    code = 1;
  } catch (...) {
    code = 1;
  }
  std::cout.flush();
  std::cerr.flush();
  // _exit: the parent's atexit handlers and static destructors are the parent's business.
  ::_exit(code);
}

std::string describeEnd(int worker, int status) {
  std::string line = "worker " + std::to_string(worker);
  if (WIFSIGNALED(status)) return line + " killed by signal " + std::to_string(WTERMSIG(status));
  return line + " exited with code " + std::to_string(WEXITSTATUS(status));
}

// The parent's side: the pipe, the workers running, and the jobs not yet queued.
class Pool {
 public:
  Pool(size_t count, const std::function<void(WorkQueue&, int)>& worker_main)
      : count_(count), worker_main_(worker_main) {
    if (::pipe(fds_) != 0)
      throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
    // Non-blocking writes: the parent feeds the pipe and watches its workers in one loop.
    ::fcntl(fds_[1], F_SETFL, ::fcntl(fds_[1], F_GETFL) | O_NONBLOCK);
  }
  ~Pool() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    ::close(fds_[0]);
  }

  void start() {
    std::cout.flush();
    std::cerr.flush();
    const pid_t parent = ::getpid();
    const int worker = next_worker_++;
    const pid_t pid = ::fork();
    if (pid == 0) runChild(fds_[0], fds_[1], worker, parent, worker_main_);
    if (pid < 0) {
      const int error = errno;
      closeQueue();  // the workers already started see the end of the queue
      while (!running_.empty()) reap(0);
      throw std::runtime_error(std::string("cannot start a worker: ") + std::strerror(error));
    }
    running_[pid] = worker;
  }

  // Queues as many job indices as the pipe takes now; closes it after the last.
  void feed() {
    while (fds_[1] >= 0 && queued_ < count_) {
      const std::uint64_t index = queued_;
      const ssize_t put = ::write(fds_[1], &index, sizeof index);
      if (put == static_cast<ssize_t>(sizeof index)) {
        ++queued_;
      } else if (put < 0 && errno == EINTR) {
        continue;
      } else {
        return;  // full (EAGAIN): the workers will make room
      }
    }
    if (queued_ == count_) closeQueue();
  }

  // Waits for a worker to end (at most 100 ms while jobs are still to be queued); replaces it
  // when it died with jobs left.
  void step(size_t& respawns_left) {
    if (fds_[1] >= 0) {
      pollfd writable{fds_[1], POLLOUT, 0};
      ::poll(&writable, 1, 100);
      reap(WNOHANG, &respawns_left);
    } else {
      reap(0, &respawns_left);
    }
  }

  bool busy() const { return !running_.empty(); }
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  void closeQueue() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    fds_[1] = -1;
  }

  bool jobsLeft() const {
    int unread = 0;
    return fds_[1] >= 0 || (::ioctl(fds_[0], FIONREAD, &unread) == 0 && unread > 0);
  }

  void reap(int options, size_t* respawns_left = nullptr) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, options);
    if (pid <= 0) return;
    const auto it = running_.find(pid);
    if (it == running_.end()) return;  // not ours
    const int worker = it->second;
    running_.erase(it);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    failures_.push_back(describeEnd(worker, status));
    if (respawns_left && *respawns_left > 0 && jobsLeft()) {
      --*respawns_left;
      start();
    }
  }

  size_t count_;
  const std::function<void(WorkQueue&, int)>& worker_main_;
  int fds_[2] = {-1, -1};
  size_t queued_ = 0;
  int next_worker_ = 0;
  std::map<pid_t, int> running_;
  std::vector<std::string> failures_;
};

}  // namespace

std::vector<std::string> runInWorkers(size_t count, int jobs,
                                      const std::function<void(WorkQueue&, int)>& worker_main) {
  if (count == 0) return {};
  const size_t workers = std::min<size_t>(count, static_cast<size_t>(std::max(jobs, 1)));
  // Workers inherit the parent's SIGPIPE disposition only until they reset it (runChild).
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  std::vector<std::string> failures;
  try {
    Pool pool(count, worker_main);
    for (size_t w = 0; w < workers; ++w) pool.start();
    size_t respawns_left = count;
    while (pool.busy()) {
      pool.feed();
      pool.step(respawns_left);
    }
    failures = pool.failures();
  } catch (...) {
    ::sigaction(SIGPIPE, &previous, nullptr);
    throw;
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  return failures;
}

}  // namespace dk
