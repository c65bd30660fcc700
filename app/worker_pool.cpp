#include "app/worker_pool.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <iostream>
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
  ::close(write_fd);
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

}  // namespace

std::vector<std::string> runInWorkers(size_t count, int jobs,
                                      const std::function<void(WorkQueue&, int)>& worker_main) {
  if (count == 0) return {};
  const int workers =
      static_cast<int>(std::min<size_t>(count, static_cast<size_t>(std::max(jobs, 1))));
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  std::vector<pid_t> pids;
  for (int w = 0; w < workers; ++w) {
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) runChild(fds[0], fds[1], w, parent, worker_main);
    if (pid < 0) {
      const int error = errno;
      ::close(fds[0]);
      ::close(fds[1]);  // the workers already started see the end of the queue
      for (const pid_t p : pids) ::waitpid(p, nullptr, 0);
      throw std::runtime_error(std::string("cannot start a worker: ") + std::strerror(error));
    }
    pids.push_back(pid);
  }
  ::close(fds[0]);
  // With every worker gone a write would raise SIGPIPE; EPIPE instead ends the loop.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  for (std::uint64_t i = 0; i < count; ++i) {
    ssize_t put = 0;
    do {
      put = ::write(fds[1], &i, sizeof i);
    } while (put < 0 && errno == EINTR);
    if (put != static_cast<ssize_t>(sizeof i)) break;
  }
  ::close(fds[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);

  std::vector<std::string> failures;
  for (int w = 0; w < workers; ++w) {
    int status = 0;
    while (::waitpid(pids[w], &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failures.push_back(describeEnd(w, status));
  }
  return failures;
}

}  // namespace dk
