// Running a program (usually the dkgrasp binary) as a child process under `timeout`, for the
// tests that check exit codes, stderr lines and the files left behind.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace dk::test {

/// True in an AddressSanitizer build (scripts/sanitize.sh): slower, and it cannot run under an
/// address-space limit (its shadow memory reserves terabytes).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// What a child process did: its wait status and everything it printed.
struct BinaryRun {
  int status = -1;  ///< as waitpid reports it; -1 when the process could not be started
  std::string out;  ///< stdout
  std::string err;  ///< stderr (or why the process could not be started)

  /// True when the process ended by exit (not by a signal).
  bool exited() const;
  /// The exit code, or -1 when killed by a signal or never started.
  int code() const;
  /// Number of newline-terminated lines on stderr.
  long errLines() const;
};

/// Starts `argv` (a program found on PATH or by its path, then its arguments) in `cwd` (empty:
/// this process's) with stdin from /dev/null, stdout and stderr into the files `out_path` and
/// `err_path`, and OMP_NUM_THREADS=1 (two shared cores); with `own_group`, in a process group
/// of its own (so that it and its children can be killed together). Returns its pid, or -1
/// with the reason in `error`. Every runner of the app tests starts its child here.
pid_t spawnCaptured(const std::vector<std::string>& argv, const std::string& cwd,
                    const std::string& out_path, const std::string& err_path, bool own_group,
                    std::string* error);

/// Runs `command` (a program found on PATH or by its path, then its arguments) under
/// `timeout -k 5 60` (300 in a sanitized build), so that a hang fails (exit 124) instead of
/// blocking, in `cwd` (empty: this process's), with stdin from /dev/null and
/// OMP_NUM_THREADS=1. stdout and stderr are captured through files in `capture_dir`, which
/// must exist and should not be the folder under test (the files are removed afterwards).
BinaryRun runUnderTimeout(const std::vector<std::string>& command, const std::string& cwd,
                          const std::string& capture_dir);

/// The same, for callers that keep the output apart: returns the wait status.
int runUnderTimeout(const std::vector<std::string>& command, const std::string& cwd,
                    const std::string& capture_dir, std::string& out, std::string& err);

}  // namespace dk::test
