#include "tests/app/support/run_binary.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

extern char** environ;

namespace dk::test {

namespace fs = std::filesystem;

// A sanitized build (scripts/sanitize.sh) runs several times slower; a hang still fails.
constexpr const char* kTimeoutSeconds = kSanitizedBuild ? "300" : "60";

bool BinaryRun::exited() const { return status >= 0 && WIFEXITED(status); }

int BinaryRun::code() const { return exited() ? WEXITSTATUS(status) : -1; }

long BinaryRun::errLines() const { return std::count(err.begin(), err.end(), '\n'); }

pid_t spawnCaptured(const std::vector<std::string>& argv_strings, const std::string& cwd,
                    const std::string& out_path, const std::string& err_path, bool own_group,
                    std::string* error) {
  std::vector<std::string> args = argv_strings;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_strings.emplace_back(*e);
  }
  env_strings.emplace_back("OMP_NUM_THREADS=1");  // two shared cores
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  if (own_group) {
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
  }
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    if (error) *error = std::string("posix_spawnp failed: ") + std::strerror(spawned);
    return -1;
  }
  return pid;
}

BinaryRun runUnderTimeout(const std::vector<std::string>& command, const std::string& cwd,
                          const std::string& capture_dir) {
  const std::string out_path = capture_dir + "/stdout.txt";
  const std::string err_path = capture_dir + "/stderr.txt";
  std::vector<std::string> argv = {"timeout", "-k", "5", kTimeoutSeconds};
  argv.insert(argv.end(), command.begin(), command.end());
  BinaryRun run;
  const pid_t pid = spawnCaptured(argv, cwd, out_path, err_path, false, &run.err);
  if (pid < 0) return run;
  while (::waitpid(pid, &run.status, 0) < 0 && errno == EINTR) {
  }
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  run.out = slurp(out_path);
  run.err = slurp(err_path);
  fs::remove(out_path);
  fs::remove(err_path);
  return run;
}

int runUnderTimeout(const std::vector<std::string>& command, const std::string& cwd,
                    const std::string& capture_dir, std::string& out, std::string& err) {
  BinaryRun run = runUnderTimeout(command, cwd, capture_dir);
  out = std::move(run.out);
  err = std::move(run.err);
  return run.status;
}

}  // namespace dk::test
